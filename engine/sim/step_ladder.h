// The judge of a motion at several time steps (MODEL.md §7, "the result
// belongs to the robot, not to the time step"): the motion is simulated at
// h/d for each divisor d of the ladder (1 first: the run's own step h) and
// judged by the §7 rules at each; it is feasible only if it is feasible at
// every step and its J_perf moves by at most `limits.step_drift` (relative,
// 1 %) over the ladder: the spread max_d J(h/d) - min_d J(h/d) over J(h).
// Its value is J_perf at h.
//
// Graded violation (0 exactly when feasible): the sum of the steps' own
// graded violations plus max(0, drift / step_drift - 1), so a search sees
// every step's rules. Every judge of the engine (the search's ranking, the
// final judge of every row, cross-seeded replays, validate, simulate) is
// this function with its ladder; the search may use a shorter one.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "engine/model/robot_model.h"
#include "engine/sim/sim_settings.h"
#include "engine/sim/summary.h"
#include "engine/sim/trajectory.h"
#include "engine/spline/joint_splines.h"

namespace jumpsweep {

// The step divisors of a replay's judge (simulate, validate, and every
// motion judged at a step of the user's choosing): h, h/2, h/4, h/8.
inline const std::vector<int>& FullLadder() {
  static const std::vector<int> divisors{1, 2, 4, 8};
  return divisors;
}

// The step divisors of the final judge of a stored row (MODEL.md §7):
// h .. h/64, the union of the full ladders of the replays at h, h/2, h/4 and
// h/8. A value so judged holds when it is replayed at any of those steps
// and judged there on its own full ladder (its drift is the spread of the
// whole ladder, so it bounds every replay's drift too).
inline const std::vector<int>& FinalLadder() {
  static const std::vector<int> divisors{1, 2, 4, 8, 16, 32, 64};
  return divisors;
}

// The simulations of a ladder, built once (the splines are pre-evaluated on
// each grid) and shared read-only.
class StepLadder {
 public:
  // divisors: ascending, starting with 1; t_final / (h / d) is an integer.
  StepLadder(const SimSettings& sim, std::vector<int> divisors);

  int size() const { return static_cast<int>(divisors_.size()); }
  int divisor(int i) const { return divisors_[i]; }
  const std::vector<int>& divisors() const { return divisors_; }
  const SimSettings& sim(int i) const { return sims_[i]; }
  const JointSplines& splines(int i) const { return splines_[i]; }

 private:
  std::vector<int> divisors_;
  std::vector<SimSettings> sims_;
  std::vector<JointSplines> splines_;
};

struct LadderJudgement {
  std::vector<int> divisors;          // of the ladder
  std::vector<double> dt_s;           // h / d, s
  std::vector<MotionSummary> steps;   // one per divisor, in ladder order
  bool feasible = false;
  double violation = 0;               // graded (see above)
  double performance = 0;             // J_perf at h, m
  double drift = 0;                   // (max_d J(h/d) - min_d J(h/d)) / max(|J(h)|, 1 mm)
  int drift_divisor = 1;              // the step farthest from J(h)
  std::vector<std::string> violations;  // "at h/4: ..." sentences (describe only)
  bool complete = true;               // every step was judged (see stop_above)
  bool simulated = true;              // every step's simulation reached t_f
  bool simulated_at_h = true;         // the simulation at h did
  std::string error;                  // the first failed step's error
  int lcp_fallbacks = 0;              // at h: LCP solves that needed enumeration
};

// Judges `free` (3 x num_free, rad) on the ladder. `describe` = false skips
// the sentences (the search's inner loop). `tr` (may be null): the
// trajectory at h, kept for the caller.
//
// `stop_above` (the search's shortcut, MODEL.md §8): once the graded
// violation of the steps judged so far exceeds it, the remaining steps are
// not simulated; the motion is infeasible, `complete` is false and its
// violation is extrapolated as (sum so far) x (ladder size / steps judged).
// The final judge never stops early.
//
// `at_h` (may be null; then `tr` must be): the same motion already judged
// on the one-step ladder {1} of the same h, model and limits (with the same
// `describe`); its step is taken as this ladder's first instead of being
// simulated again, and the judgement is the same, bit for bit (the search's
// lazy ladder judges a candidate at h first and goes on only for some).
LadderJudgement JudgeOnLadder(const RobotModel& model, const StepLadder& ladder,
                              const FeasibilityLimits& limits, const double* free,
                              bool describe = true, Trajectory<double>* tr = nullptr,
                              double stop_above = INFINITY,
                              const LadderJudgement* at_h = nullptr);

// "h" for divisor 1, else "h/d".
std::string StepName(int divisor);

}  // namespace jumpsweep
