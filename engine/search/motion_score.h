// The search's ranking of a motion (MODEL.md §7): feasibility first, then
// task performance. A run's value is the best J_perf among feasible motions,
// so the regularizing residuals of the least-squares problem (posture,
// rate, drift) play no part here.
//
//   fitness = -J_perf + box                    if feasible
//           = kInfeasibleOffset + violation + box   otherwise (search.penalty = 0)
//           = -J_perf + penalty violation + box     otherwise (search.penalty > 0)
// where `violation` is the graded §7 violation of Summarize() (0 iff
// feasible) and box = sum_i |x_i - clamp(x_i)| (rad) the distance of the
// point outside the joint limits (the motion simulated is always that of
// the clamped point). Lower is better.
//
// The §7 judge is the run's MotionJudge (engine/spec/motion_judge.h) on the
// search's step ladder (search.ladder; the final judge of every row uses
// the ladder h, h/2, ..., h/64). Robust
// objective: J_perf is the minimum over the nominal model and the
// scenarios, `violation` their sum (0 iff feasible in each).
//
// Co-design (engine/spec/design.h): x = [3 x num_free control points (rad),
// then one coordinate per design value in normalized units [0, kDesignSpan]];
// each evaluation simulates the model of the spec at those values. With search.penalty = 0 (strict
// feasibility first), |J_perf| < kInfeasibleOffset, so every feasible motion
// ranks ahead of every infeasible one. A penalty > 0 (m per unit of graded
// violation) lets the population straddle the constraint boundary, where
// the best jumps ride their torque limits; the best *feasible* candidate is
// what the search keeps either way.
#pragma once

#include <memory>
#include <vector>

#include "engine/spec/design.h"
#include "engine/spec/motion_judge.h"
#include "engine/spec/run_spec.h"
#include "engine/sim/summary.h"

namespace jumpsweep::search {

inline constexpr double kInfeasibleOffset = 100.0;

struct MotionScore {
  double fitness = 0;
  bool feasible = false;
  double performance = 0;  // J_perf, m
  double violation = 0;    // graded §7 violation
};

// The divisors of the search's step ladder (search.ladder).
std::vector<int> SearchLadder(const RunSpec& spec);

// What a score needs, built once per run and shared read-only.
struct ScoreContext {
  // The search's judge: its ladder (SearchLadder), its cutoff and margin.
  explicit ScoreContext(const RunSpec& spec);
  // The exact judge on `divisors` (no cutoff, no margin): cross-seeded
  // replays, the search-quality benchmark.
  ScoreContext(const RunSpec& spec, const std::vector<int>& divisors);
  MotionJudge judge;   // on the search's ladder, with the robust scenarios
  // The final judge (FinalLadder, no margins) for search.verify > 0.
  std::shared_ptr<const MotionJudge> final_judge;
  double penalty = 0;  // search.penalty
  // Per coordinate: the joint limits on the free points (rad), then
  // [0, kDesignSpan] for each design coordinate.
  std::vector<double> lower, upper;
  RunSpec spec;                           // co-design: the spec each evaluation designs
  std::vector<DesignCoordinate> design;   // empty: the model above is the only one
  int num_motion = 0;                     // 3 x num_free

 private:
  ScoreContext(const RunSpec& spec, MotionJudge judge);
};

// A search point split into its motion (clamped control points, rad) and
// its design values (in the keys' units).
struct SplitPoint {
  std::vector<double> motion;
  std::vector<double> design;
};
SplitPoint Split(const ScoreContext& context, const std::vector<double>& x);

// Simulates clamp(x) in double precision and ranks it. Thread-safe.
MotionScore ScoreMotion(const ScoreContext& context, const std::vector<double>& x);

// The same rank by the final judge (search.verify); context.final_judge set.
MotionScore VerifyMotion(const ScoreContext& context, const std::vector<double>& x);

// clamp(x) to the joint limits.
std::vector<double> ClampToLimits(const ScoreContext& context, std::vector<double> x);

}  // namespace jumpsweep::search
