// A run's motion at the run level: simulate a RunSpec's control points with
// its own model, settings and splines, and judge the result by its own §7
// rules. The lower layers (engine/sim/) take these pieces one by one.
#pragma once

#include <vector>

#include "engine/sim/simulate_double.h"
#include "engine/sim/summary.h"
#include "engine/spec/run_spec.h"

namespace jumpsweep {

// Simulates `free` (3 x spec.sim.layout.num_free, joint-major, rad).
Trajectory<double> SimulateMotion(const RunSpec& spec, const std::vector<double>& free);

// Summarize(spec.limits, model, tr, describe).
MotionSummary Summarize(const RunSpec& spec, const RobotModel& model, const Trajectory<double>& tr,
                        bool describe = true);

}  // namespace jumpsweep
