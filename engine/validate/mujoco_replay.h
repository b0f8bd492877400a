// Replay of a run's motion in MuJoCo (2.2, C API), an engine independent of
// jumpsweep's own time stepping and contact model (MODEL.md §11). The leg's
// MJCF is generated from the run's RobotModel (mujoco_model.h).
//
// Prescribed joints: MuJoCo has no prescribed-motion joints, so the active
// joints are driven by stiff PD servos without feedforward,
//   tau = kp (q_ref(t) - q) + kv (qdot_ref(t) - qdot),
// q_ref the run's splines evaluated in continuous time. A torque-limited
// replay clamps tau to the motor's range (motor_limits.h): a motion that
// needs more torque than the motor has is then not followed, and the
// tracking error, the time at the limit and the outcome show by how much.
// The integrator is MuJoCo's semi-implicit Euler at a step well below the
// servo's period (explicit servo damping needs kv ts / I < 2 for the
// smallest effective joint inertia I, ~2e-3 kg m^2 at the ankle), chosen by
// halving until the outcome no longer changes (ReplayInMujoco). MuJoCo
// 2.2.2's "implicit" integrator was tried and rejected: on the standing
// squat it sustains a ~10 Hz rocking of the foot on its contacts (heel force
// swinging between 2.5 and 9.3 N for 0.5 s) where Euler settles to the
// static 5.69 N. The servo torque is the motor torque to compare with
// jumpsweep's tau_a (the spring's torque is applied separately, as a
// generalized force).
//
// Spring (MODEL.md §3): the same length function l(q) and force law, applied
// as qfrc_applied = -T dl/dq_a. Engagement is detected on MuJoCo's own knee
// angle (the first step at which the knee, extending, reaches theta0);
// release after the first step after engagement without contact force.
//
// Contact: MuJoCo's soft, convex contact (Todorov 2014): a constraint
// violation is allowed and pushed back by a spring-damper reference
// acceleration with time constant `contact_timeconst_s` and damping ratio
// `contact_dampratio` (solref), impedance solimp = (0.9, 0.95, 1 mm) (the
// default); friction on a pyramidal cone with mu (condim 3). Unlike the
// complementarity of MODEL.md §4 it lets the contact penetrate slightly and
// creep tangentially under static friction.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/sim/summary.h"
#include "engine/sim/trajectory.h"
#include "engine/spec/run_spec.h"
#include "engine/validate/mujoco_settings.h"

namespace jumpsweep::validate {

// The replay, sampled on jumpsweep's grid t_k = k h (h = spec.sim.dt_s);
// extremes, times and events over every MuJoCo step of [0, t_f].
struct MujocoReplay {
  bool ok = false;
  std::string error;           // why not ok (MuJoCo warning, load error, step not converged)
  double timestep_s = 0;       // MuJoCo's step, s
  int substeps = 0;            // MuJoCo steps per jumpsweep step
  bool torque_limited = false; // the servos were force-limited
  // State at t_k (N + 1).
  std::vector<std::array<double, 2>> com;   // COM (x, z), m
  std::vector<std::array<double, 3>> q_a;   // active joints (hip, knee, ankle), rad
  // Means over step k (N).
  std::vector<std::array<double, 3>> tau;   // servo (motor) torques, N m
  std::vector<std::array<double, 2>> normal_force;  // heel, toe, N
  // Outcome.
  double jump_height_m = 0;                 // z_com(t_f) - z_stand
  double jump_distance_m = 0;               // x_com(t_f) - x_com(0)
  double performance_m = 0;                 // the task's J_perf (height or distance)
  double final_trunk_angle_deg = 0;         // alpha_trunk(t_f)
  // Flights, as the engine counts them (MODEL.md §7) on its grid of h: a
  // flight is a maximal run of steps over which heel and toe carry no load
  // (mean normal force below airborne_force_N); a jump when it lasts >=
  // limits.min_flight_s and is entered moving up, unweighting when entered
  // moving down (or at rest), else a hop. A touchdown is a flight that ends
  // in contact before t_f.
  std::vector<Flight> flights;
  int jumps = 0, unweightings = 0, touchdowns = 0;
  double takeoff_time_s = -1;               // the first jump's take-off; -1: none
  // Motors and tracking.
  std::array<double, 3> peak_torque_Nm{};   // max |tau_j| (means over jumpsweep's steps)
  std::array<double, 3> peak_servo_torque_Nm{};  // max |tau_j| over MuJoCo's steps
  // Time each joint's servo torque is at its limit (torque-limited: clamped
  // to the range) or beyond the motor's range (unlimited), s.
  std::array<double, 3> time_at_limit_s{};
  std::array<double, 3> tracking_error_rad{};  // max |q_j - q_ref_j(t)| per joint
  double max_tracking_error_rad = 0;        // the largest of them
  // Contact.
  std::array<double, 2> peak_normal_force_N{};      // heel, toe
  std::array<double, 2> peak_tangential_force_N{};  // heel, toe
  // Slip: the distance the foot's material point at each contact slides
  // along the floor while that contact carries load (the integral of its
  // tangential speed), m. Rolling of the spheres is not slip.
  std::array<double, 2> slip_m{};
  double max_penetration_m = 0;             // deepest heel or toe below the floor
  double settle_drift_m = 0;                // |x| drift of the ankle while settling, m
  bool spring_engaged = false;
  double engage_time_s = -1;
  // The step choice (ReplayInMujoco): |J_perf(timestep) - J_perf(2 timestep)|
  // at the last halving (NaN when not measured) and the halvings made.
  double step_change_m = 0;
  int halvings = 0;
};

// The replay at a step chosen as MujocoSettings says: from max_timestep_s,
// halved on an instability (bad qacc), then halved until J_perf changes by
// less than step_tolerance_m; the finer of the last two replays is
// returned, its step_change_m the change. Not ok (with the reason) when the
// step needs more than max_halvings halvings.
MujocoReplay ReplayInMujoco(const RunSpec& spec, const std::vector<double>& free,
                            const MujocoSettings& settings = {});
namespace internal {
// One replay at h / ceil(h / settings.max_timestep_s).
MujocoReplay ReplayOnce(const RunSpec& spec, const std::vector<double>& free,
                        const MujocoSettings& settings);
}  // namespace internal

// The replay against jumpsweep's own simulation of the same motion.
struct ReplayComparison {
  double jump_height_m = 0, mujoco_jump_height_m = 0;
  double performance_m = 0, mujoco_performance_m = 0;  // the task's J_perf
  double takeoff_time_s = -1, mujoco_takeoff_time_s = -1;
  // RMS over steps of (tau_mujoco - tau_jumpsweep) per joint, N m, and the
  // peaks |tau| of each.
  std::array<double, 3> torque_rms_diff_Nm{};
  std::array<double, 3> peak_torque_Nm{}, mujoco_peak_torque_Nm{};
  // The same over the stance steps before take-off only (both in contact).
  std::array<double, 3> stance_torque_rms_diff_Nm{};
  double max_tracking_error_rad = 0, max_penetration_m = 0;
};
ReplayComparison CompareReplay(const RunSpec& spec, const Trajectory<double>& tr,
                               const MotionSummary& summary, const MujocoReplay& replay);

}  // namespace jumpsweep::validate
