// The part of a motion's summary that `simulate` and `optimize` print alike.
#pragma once

#include <ostream>

#include "engine/sim/step_ladder.h"
#include "engine/sim/summary.h"
#include "engine/spec/run_spec.h"

namespace jumpsweep::cli {

// Take-off, per-joint peak torques and velocities against their limits, and
// the spring (engagement, rest length, peak tension, energy stored).
void PrintMotionSummary(std::ostream& os, const RunSpec& spec, const MotionSummary& s);

// The step ladder (MODEL.md §7): J_perf, peak torques and the fastest
// touchdown at each step, and the drift of J_perf.
void PrintLadder(std::ostream& os, const LadderJudgement& ladder);

}  // namespace jumpsweep::cli
