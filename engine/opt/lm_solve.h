// Levenberg-Marquardt on the JumpCost penalty problem (MODEL.md §5-§6), with
// penalty continuation. Stage i of S solves the problem with the penalty
// weights (all but performance) scaled by 10^(i - S + 1), from the previous
// stage's point, so the last stage is the problem of `params` itself. Each
// stage gets an equal share of solver.max_iterations, the last what is left.
// Dense QR, one thread, silent; exact Jacobians (Jets through the
// simulation). What the point is worth is not decided here: the run's judge
// (engine/pipeline/) re-simulates and judges it, and may fall back along
// `path`.
#pragma once

#include <string>
#include <vector>

#include "engine/model/robot_model.h"
#include "engine/opt/jump_cost.h"
#include "engine/spec/cost_settings.h"
#include "engine/spline/joint_splines.h"

namespace jumpsweep {

struct LmSolution {
  std::vector<double> x;                  // the last point, rad (not clamped to the joint box)
  std::vector<std::vector<double>> path;  // the start, then every accepted step of every stage
  double initial_cost = 0;  // 0.5 |r|^2 at the start in params' own weights (0: it does not simulate)
  double final_cost = 0;    // Ceres' final cost of the last stage solved
  int iterations = 0;       // LM iterations over all stages
  bool failed = false;      // Ceres ended in FAILURE (a simulation failed in a step)
  std::string termination;  // Ceres' termination type of the last stage (CONVERGENCE, ...)
  std::string message;      // and its message
};

// `stages` >= 1. solver.print_ceres_report: Ceres' full report of each
// stage to stderr, headed "<label> stage <i>".
LmSolution SolveLm(const JumpCostParams& params, const RobotModel& model, const JointSplines& splines,
                   const SolverSettings& solver, std::vector<double> x, int stages,
                   const std::string& label);

}  // namespace jumpsweep
