// The part of a motion's summary that `simulate` and `optimize` print alike.
#pragma once

#include <ostream>

#include "engine/sim/summary.h"
#include "engine/spec/run_spec.h"

namespace jumpsweep::cli {

// Take-off, per-joint peak torques and velocities against their limits, and
// the spring (engagement, rest length, peak tension, energy stored).
void PrintMotionSummary(std::ostream& os, const RunSpec& spec, const MotionSummary& s);

}  // namespace jumpsweep::cli
