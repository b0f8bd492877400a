// The judge of a run's motion (MODEL.md §7): the step ladder
// (engine/sim/step_ladder.h) under the run's model and, for a robust run,
// under each of its scenarios too. One implementation for every judge of
// the engine: the search's ranking (with the search's ladder), the final
// judge of every row and of every cross-seeded replay (the full ladder h,
// h/2, h/4, h/8), `validate` and `simulate`.
//
//   feasible     = feasible on the ladder under the nominal model and under
//                  every scenario;
//   performance  = the least J_perf at h over them (the nominal one for a
//                  plain run): the run's value;
//   violation    = the sum of their graded violations (0 iff feasible).
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "engine/sim/step_ladder.h"
#include "engine/spec/run_spec.h"

namespace jumpsweep {

struct MotionVerdict {
  bool feasible = false;
  double performance = 0;          // the value: worst case over nominal and scenarios, m
  double violation = 0;            // graded
  std::vector<std::string> violations;  // "scenario: at h/4: ..." (describe only)
  bool simulated = true;           // every simulation reached t_f
  std::string error;               // the first failure
  LadderJudgement nominal;         // the nominal model's ladder
  // Robust objective: the nominal J_perf and where the worst case is
  // ("nominal" or a scenario name); NaN and empty for a plain run.
  double nominal_performance = std::numeric_limits<double>::quiet_NaN();
  std::string worst_scenario;
};

// A search's means (MODEL.md §8): the fractions by which it tightens the
// limits. `limits`: the torque, velocity, trunk-angle and penetration
// limits x (1 - limits), the touchdown zone / (1 - limits); `touchdown`:
// the approach-speed limit x (1 - touchdown) and the touchdown zone
// / (1 - touchdown) besides; `drift`: the step drift
// limit x (1 - drift). The final judge has none.
struct JudgeMargins {
  double limits = 0;
  double touchdown = 0;
  double drift = 0;
};

// The spec's search margins (search.margin, .touchdown_margin, .drift_margin).
JudgeMargins SearchMargins(const RunSpec& spec);

class MotionJudge {
 public:
  // The run's model and scenarios, each with its ladder of `divisors`.
  // `stop_above`: JudgeOnLadder's shortcut for a search (the final judge
  // keeps the default, never).
  // `margins`: a search's tightened limits (the final judge keeps none).
  MotionJudge(const RunSpec& spec, std::vector<int> divisors = FullLadder(),
              double stop_above = INFINITY, JudgeMargins margins = {});

  // Judges `free` (3 x num_free, rad). `model` overrides the nominal model
  // (co-design: the designed model; a co-design run has no scenarios).
  // `nominal_at_h`: the nominal ladder's first step, judged already
  // (JudgeOnLadder's at_h; the scenarios are simulated at every step).
  MotionVerdict Judge(const double* free, bool describe = true,
                      const RobotModel* model = nullptr,
                      const LadderJudgement* nominal_at_h = nullptr) const;
  MotionVerdict Judge(const std::vector<double>& free, bool describe = true,
                      const RobotModel* model = nullptr) const {
    return Judge(free.data(), describe, model);
  }

  const FeasibilityLimits& limits() const { return limits_; }
  const StepLadder& ladder() const { return nominal_.ladder; }
  const RobotModel& model() const { return nominal_.model; }

 private:
  struct Case {
    std::string name;
    RobotModel model;
    StepLadder ladder;
  };
  FeasibilityLimits limits_;
  double stop_above_;
  Case nominal_;
  std::vector<Case> scenarios_;
};

}  // namespace jumpsweep
