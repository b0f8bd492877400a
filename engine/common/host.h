// The name of the machine this process runs on, recorded with claims and
// leases (the scheduler, cross-seeding, `optimize --db`).
#pragma once

#include <string>

namespace jumpsweep {

// gethostname(2), or "unknown" if it fails.
std::string HostName();

}  // namespace jumpsweep
