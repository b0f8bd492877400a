// A local search along the boundary of the §7 rules (MODEL.md §7, §8):
// sequential linear programming in a trust region, from a feasible motion,
// and the rules that pin the point where it stops.
//
// At x (3 x num_free free control points, rad) the motion is simulated with
// Jets on each step of the given ladder (the search's: h and h/8), which
// gives J_perf(h) and each rule near its limit to first order, with exact
// gradients. Each rule is a row g(x) <= 0, normalized by its limit:
//   torque       (tau_kj - upper_j(omega)) / tau_s,j, (lower_j(omega) - tau_kj) / tau_s,j
//                (the motors' range x limit_slack at the step's mean speed)
//   speed        (+-qdot_j(t) - qdot_max) / qdot_max at the times where |qdot_j|
//                can peak on the continuous spline (its knots and qddot's roots)
//   penetration  (-phi_k - limit) / limit
//   clearance    (clearance - z_point,k) / 1 cm (ankle, knee, hip, trunk top)
//   approach     (-v_n,k - v_td) / 1 cm/s on each approach step of heel and
//                toe (summary.h: free within the zone, or the step an impulse
//                starts; not the step a point leaves the ground, which counts as 0)
//   zone         (zone - phi_k) / 1 cm on every other free step (no new approach)
//   last step    -(phi_{N-1} + h v_n(t_f)) / 1 cm for a point free over the
//                last step (the velocity-level contact does not start there)
//   trunk        (+-alpha_trunk(t_f) - limit) / limit
//   height       (0.8 z_stand - z_com(t_f)) / (0.8 z_stand) (broad jump)
//   drift        +-(J(h/d) - J(h)) / |J(h)| - step_drift
// with the limits given (the search's, tightened by its margins). Rows more
// than `row_window` inside their limit are left out.
//
// Each iteration solves the LP  max grad J . d  subject to the rows
// linearized, each kept c_i Delta^2 inside its limit, |d_i| <= Delta and
// the joint limits, the rows relaxed by one slack of large cost so that the
// LP always has a point (engine/opt/linear_program.h). The step is taken
// when `judge` (the search's own) finds x + d feasible and better; then
// Delta doubles (to max_step). Otherwise the rules are linearized at x + d,
// each row broken by more than predicted, by e at a step of length s, gets
// the curvature c_i = max(c_i, 2 e / s^2), and Delta halves. The walk ends
// when Delta < min_step or the LP predicts less than min_gain. The discrete
// rules (one jump, which steps are in contact) are not rows: the judge
// decides them.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/model/robot_model.h"
#include "engine/sim/step_ladder.h"
#include "engine/sim/summary.h"

namespace jumpsweep {

// The rules near their limits at one point, to first order.
struct RuleRows {
  bool simulated = true;            // every Jet simulation reached t_f
  double value = 0;                 // J_perf at h, m
  Eigen::VectorXd grad;             // dJ_perf / dx, m/rad
  std::vector<double> g;            // each row's value (<= 0: within its limit)
  std::vector<Eigen::VectorXd> a;   // its gradient, per rad
  std::vector<int64_t> key;         // which rule, ladder step, time step and index
};

// The rows of `limits` at x on `ladder` (see the header comment).
RuleRows LinearizeRules(const RobotModel& model, const StepLadder& ladder,
                        const FeasibilityLimits& limits, const std::vector<double>& x,
                        double row_window);

// A row's key in words: "knee torque (upper) at h, step 84 (t = 0.42 s)".
std::string RuleRowName(int64_t key, const StepLadder& ladder);

struct RidgeWalkOptions {
  double initial_step = 0.003;  // Delta, rad
  double max_step = 0.05;       // rad
  double min_step = 1e-5;       // rad
  double min_gain = 1e-7;       // m: the LP's predicted gain that ends the walk
  int max_iterations = 200;     // linearizations
  double row_window = 0.3;      // rows farther than this (normalized) inside their limit are left out
  double binding = 1e-3;        // a row within this (normalized) of its limit at the end is binding
};

struct RidgeWalkResult {
  std::vector<double> x;             // the last accepted point
  double value = 0;                  // its J_perf at h by the judge, m
  int iterations = 0;                // linearizations
  int accepted = 0;                  // steps taken
  int judged = 0;                    // trial points judged
  std::string stop;                  // why it ended
  std::vector<std::string> binding;  // the rows within `binding` of their limit at x, named
};

// The judge of a trial point: its J_perf at h if feasible, else nullopt.
using RidgeJudge = std::function<std::optional<double>(const std::vector<double>&)>;

// Walks from x0 (feasible by `judge`, with value value0). `limits` and
// `ladder`: the rules to linearize (the search's tightened limits on its
// ladder); `lower`, `upper`: the joint limits on x (rad).
RidgeWalkResult WalkRidge(const RobotModel& model, const StepLadder& ladder,
                          const FeasibilityLimits& limits, const std::vector<double>& lower,
                          const std::vector<double>& upper, std::vector<double> x0, double value0,
                          const RidgeJudge& judge, const RidgeWalkOptions& options = {});

}  // namespace jumpsweep
