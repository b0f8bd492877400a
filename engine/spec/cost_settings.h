// Settings of the local stage (MODEL.md §6): the penalty weights of the
// least-squares cost, what its velocity residuals bound, and the Ceres
// solver's limits. Plain data: the run spec holds them, JumpCost and
// the LM solve (engine/opt/lm_solve.h) read them.
#pragma once

namespace jumpsweep {

// What the velocity-limit residuals bound (MODEL.md §6): qdot_j at the times
// where |qdot_j| can peak on the continuous spline (its knots and the roots
// of qddot_j, engine/spline/speed_peaks.h), which is what §7 judges
// (default), or the control points of the derivative spline, the paper's
// conservative form.
enum class VelocityOn { kSpline, kControlPoints };

struct Weights {
  double performance = 1.0;  // on (J_target - J_perf), 1/m
  double torque = 1.0;       // on each torque-limit excess, 1/(N m)
  double velocity = 1.0;     // on each velocity-limit excess (samples or control points), s/rad
  double posture = 10.0;     // on alpha_trunk(t_f), 1/rad
  double rate = 1.0;         // on alphadot_trunk(t_f), s/rad
  double drift = 1.0;        // vertical: on x_com(t_f) - x_com(0), 1/m
  double height = 10.0;      // broad: on max(0, 0.85 z_stand - z_com(t_f)), 1/m
  double touchdown = 1000.0; // on each approaching point's downward speed over limits.touchdown_speed, s/m
};

struct SolverSettings {
  int max_iterations = 100;
  double function_tolerance = 1e-6;
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-8;
  int continuation_stages = 2;  // penalty continuation stages (1: none)
  // Not a run key (it changes no result): print Ceres' full report of every
  // stage to stderr (`optimize --ceres-report`).
  bool print_ceres_report = false;
};

}  // namespace jumpsweep
