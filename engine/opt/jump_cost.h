// The penalty least-squares problem of MODEL.md §6 (the paper's Eq. 7-8) as
// one Ceres residual functor over the 3 x num_free free control points.
//
// Residual layout (all weights from JumpCostParams::weights):
//   [0]    w_perf (J_target - J_perf): J_target = 1 m (vertical) or 2 m (broad);
//          J_perf = z_com(t_f) - z_stand, or x_com(t_f) - x_com(0).
//   [1]    w_post alpha_trunk(t_f)          (upright at t_f, rad)
//   [2]    w_rate alphadot_trunk(t_f)       (rad/s)
//   [3]    vertical: w_drift (x_com(t_f) - x_com(0)); broad: w_height
//          max(0, 0.85 z_stand - z_com(t_f)) (keeps the §7 bound 0.8 z_stand)
//   [4 .. 4 + 6N)   torque excess (Eq. 8, only where a limit is exceeded):
//          w_tau max(0, tau_kj - upper_kj), w_tau max(0, lower_kj - tau_kj), the
//          motors' range at the step's mean joint speed (engine/motor/motor.h;
//          the box: +-tau_max)
//   [.. + 6 S) velocity excess w_v max(0, |qdot_j(t_s)| - qdot_max) (as two
//          one-sided rows) at the S = MaxSpeedCriticalTimes slots of each
//          joint: its knots and the roots of qddot_j, where |qdot_j| peaks on
//          the continuous spline (limits.velocity_on = spline, the default:
//          what §7 judges; unused slots are 0; t_s is found in double, and
//          at an interior extremum dt_s/dP does not enter, so the Jet is
//          exact), or [.. + 6 (n_ctrl - 1)) on the derivative control points
//          Q_i = p (P_{i+1} - P_i) / (u_{i+p+1} - u_{i+1}) of each joint
//          (control_points: the paper's form, conservative by the convex hull).
//   [.. + 2 N) touchdown excess w_td max(0, -v_n(t_k) - v_td), v_td = a_td h, for the heel
//          and the toe at each step k whose normal impulse starts there
//          (MODEL.md §7: a landing at speed v is an impact).
//   [.. + 3 num_free)  joint limits: w_bound (x - clamp(x, lower, upper)).
// LM solves the problem at the run's step h only; the rules at the finer
// steps of the ladder (MODEL.md §7) are left to the final judge, which
// re-simulates every LM point at h, h/2, h/4 and h/8 (Jets at h/8 would
// cost 8x per iteration).
// Joint limits (Table II) are enforced by projection: the motion simulated is
// always that of clamp(x) (so by the convex-hull property the path obeys the
// limits exactly), and the last block pulls x back into the box. This is
// used instead of Ceres' parameter bounds, whose projected line search cost
// about three Jacobian evaluations per iteration here (5x the time).
// Gradients are exact: the functor is templated and runs Simulate<T> (spline,
// engagement root, dynamics, Lemke, time stepping) with Ceres Jets.
#pragma once

#include "engine/model/robot_model.h"
#include "engine/model/task.h"
#include "engine/motor/motor.h"
#include "engine/spec/cost_settings.h"
#include "engine/sim/sim_settings.h"
#include "engine/spline/joint_splines.h"

namespace jumpsweep {

// What the cost needs of a run (JumpCostParamsOf in pipeline/local_solve.h builds it
// from a RunSpec).
struct JumpCostParams {
  Task task = Task::kVertical;
  SimSettings sim;
  Weights weights;
  Motors motors;                       // the torque bound (engine/motor/motor.h)
  double velocity_limit_radps = 20.0;  // qdot_max
  VelocityOn velocity_on = VelocityOn::kSpline;
  double touchdown_speed_mps = 1e-4;  // v_td, m/s
  double touchdown_zone_m = 1e-4;     // a free heel or toe this close approaches, m
};

struct JumpCostLayout {
  int num_params = 0;
  int num_residuals = 0;
  int torque_offset = 4;
  int velocity_offset = 0;
  int speed_slots = 0;       // per joint (velocity_on = spline)
  int touchdown_offset = 0;
  int bound_offset = 0;
};

// Weight of the joint-limit residuals, 1/rad.
inline constexpr double kBoundWeight = 10.0;

JumpCostLayout MakeJumpCostLayout(const JumpCostParams& params);

class JumpCost {
 public:
  JumpCost(JumpCostParams params, const RobotModel& model, const JointSplines& splines);

  // T = double or ceres::Jet<double, kJetStride>. Returns false (a failed
  // evaluation, which Ceres rejects) when the simulation fails.
  template <typename T>
  bool operator()(T const* const* params, T* residuals) const;

  const JumpCostLayout& layout() const { return layout_; }

 private:
  const JumpCostParams spec_;
  const RobotModel& model_;
  const JointSplines& splines_;
  JumpCostLayout layout_;
  double standing_com_z_m_;
};

}  // namespace jumpsweep
