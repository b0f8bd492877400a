// The search's ranking of a point (MODEL.md §7): feasibility first, then
// task performance. A run's value is the best J_perf among feasible motions,
// so the regularizing residuals of the least-squares problem (posture,
// rate, drift) play no part here.
//
//   fitness = -J_perf + box                    if feasible
//           = kInfeasibleOffset + violation + box   otherwise (penalty = 0)
//           = -J_perf + penalty violation + box     otherwise (penalty > 0)
// where `violation` is the graded §7 violation of the point's judgement (0
// iff feasible) and box = sum_i |x_i - clamp(x_i)| the distance of the
// point outside its SearchBox (rad for control points; the point judged is
// always the clamped one). Lower is better. With penalty = 0 (strict
// feasibility first), |J_perf| < kInfeasibleOffset, so every feasible point
// ranks ahead of every infeasible one. A penalty > 0 (m per unit of graded
// violation) lets the population straddle the constraint boundary, where
// the best jumps ride their torque limits; the best *feasible* candidate is
// what the search keeps either way.
//
// Who judges the point is the caller's (engine/pipeline/search_score.h: the
// run's Judge on the search's ladder); the search sees only MotionScores.
#pragma once

#include <vector>

namespace jumpsweep::search {

inline constexpr double kInfeasibleOffset = 100.0;

struct MotionScore {
  double fitness = 0;
  bool feasible = false;
  double performance = 0;  // J_perf, m
  double violation = 0;    // graded §7 violation
};

// Per search coordinate, its bounds: the joint limits of the control points
// (rad), then any other coordinates' (a co-design's normalized units).
struct SearchBox {
  std::vector<double> lower, upper;
};

// clamp(x) into the box.
std::vector<double> Clamp(const SearchBox& box, std::vector<double> x);

// The score of a point judged (feasible, J_perf in m, graded violation)
// `box_distance` outside the box, at `penalty` (m per unit of violation).
MotionScore RankMotion(bool feasible, double performance, double violation, double box_distance,
                       double penalty);

// The candidate to keep of two (a restart's best, the rescue's): feasible
// before infeasible; among feasible ones the value, J_perf; else the lower
// fitness.
bool Better(const MotionScore& a, const MotionScore& b);

}  // namespace jumpsweep::search
