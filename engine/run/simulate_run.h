// One motion simulated and judged, no optimization: what `jumpsweep simulate`
// prints and the Python module's simulate() returns (docs/python.md).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/sim/simulate.h"
#include "engine/spec/motion_judge.h"
#include "engine/spec/run_spec.h"

namespace jumpsweep::run {

// The motion's free control points (rad): the spec's `free_points` when it
// has them, else the initial guess named `init` (linear, hold-extend or
// sequenced). Throws SpecError("init", ...) for an unknown guess.
struct ChosenMotion {
  std::vector<double> free_points;
  std::string origin;  // "free_points" or the guess's name
};
ChosenMotion ChooseMotion(const RunSpec& spec, const std::string& init = "linear");

// Splits the simulate option `init` off a flat object of run keys (it is not
// a run key) and resolves the rest. Throws SpecError naming the key.
struct SimulateInput {
  RunSpec spec;
  std::string init = "linear";
};
SimulateInput ResolveSimulateInput(nlohmann::json keys);

// The free points' count a run's layout needs: 3 joints x num_free.
int FreePointCount(const RunSpec& spec);

// `free` has FreePointCount(spec) finite values, else SpecError("free_points",
// "... expected N values ...").
void CheckFreePoints(const RunSpec& spec, const std::vector<double>& free);

struct SimulateOutput {
  Trajectory<double> trajectory;  // at the run's step h
  MotionVerdict verdict;          // the judge's, on the step ladder (MODEL.md §7)
  const MotionSummary& at_h() const { return verdict.nominal.steps.front(); }
};

// The motion simulated at h and judged on the run's step ladder.
SimulateOutput SimulateRun(const RunSpec& spec, const std::vector<double>& free);

// The judge's verdict only (no trajectory kept): the batch path.
MotionVerdict JudgeRun(const RunSpec& spec, const std::vector<double>& free);

// `simulate --json`: the summary at h, the ladder's verdict (`feasible`,
// `violations`) and the ladder itself.
nlohmann::json SimulateSummaryJson(const SimulateOutput& out, const std::string& origin);

}  // namespace jumpsweep::run
