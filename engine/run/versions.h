// The versions recorded with every stored run (docs/database.md).
#pragma once

#include <string>

namespace jumpsweep::run {

std::string EngineVersion();  // "0.1.0 (model 1, commit abc...)"
std::string GitCommit();      // HEAD when the library was built (12 hex digits), or "unknown"

}  // namespace jumpsweep::run
