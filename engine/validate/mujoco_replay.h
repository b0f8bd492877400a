// Replay of a run's motion in MuJoCo (2.2, C API), an engine independent of
// jumpsweep's own time stepping and contact model.
//
// The leg is generated as MJCF from the run's RobotModel (MODEL.md §2): the
// foot is the root body on a planar base (slide x, slide z, hinge about -y,
// so that angles are counter-clockwise in (x, z) as in MODEL.md §1), calf,
// thigh and trunk hang off it by hinges about +y (so each hinge angle is the
// MODEL.md joint angle: q_ankle = alpha_foot - alpha_calf, ...). Each link's
// inertial is its mass, its COM from Table I and its rotational inertia about
// the y axis (the other two principal moments are set equal; motion is planar
// so they never act). Heel and toe are small spheres whose lowest point is the
// contact point (∓e/2, -d) of the foot; only they collide, and only with the
// floor plane (no self-collision, as in jumpsweep).
//
// Prescribed joints: MuJoCo has no prescribed-motion joints, so the active
// joints are driven by stiff PD servos without feedforward,
//   tau = kp (q_ref(t) - q) + kv (qdot_ref(t) - qdot),
// q_ref the run's splines evaluated in continuous time. The integrator is
// MuJoCo's semi-implicit Euler at a step well below the servo's period
// (explicit servo damping needs kv ts / I < 2 for the smallest effective
// joint inertia I, ~2e-3 kg m^2 at the ankle). MuJoCo 2.2.2's "implicit"
// integrator was tried and rejected: on the standing squat it sustains a
// ~10 Hz rocking of the foot on its contacts (heel force swinging between
// 2.5 and 9.3 N for 0.5 s) where Euler settles to the static 5.69 N. The
// servo's tracking error is
// reported; the servo torque is the motor torque to compare with jumpsweep's
// tau_a (the spring's torque is applied separately, as a generalized force).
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
// creep tangentially under static friction. See MODEL.md, "Replay in MuJoCo".
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/spec/run_spec.h"
#include "engine/sim/summary.h"
#include "engine/sim/trajectory.h"

namespace jumpsweep::validate {

struct MujocoSettings {
  double max_timestep_s = 1e-4;         // MuJoCo's step: h / ceil(h / this), s
  double kp_Nm_per_rad = 2e4;           // servo stiffness
  double kv_Nms_per_rad = 20;           // servo damping
  double contact_timeconst_s = 0.005;   // solref[0]: contact spring time constant, s
  double contact_dampratio = 1.0;       // solref[1]
  double contact_radius_m = 0.002;      // heel and toe spheres
  double settle_s = 0.2;                // joints held at q_start before t = 0 (settles the soft contact)
  double airborne_force_N = 1e-6;       // heel + toe normal force below this: airborne, N
};

// The MJCF text of the leg for `model` (friction mu, step timestep_s).
std::string MakeMjcf(const RobotModel& model, double friction, double timestep_s,
                     const MujocoSettings& settings);

// The replay, sampled on jumpsweep's grid t_k = k h (h = spec.sim.dt_s).
struct MujocoReplay {
  bool ok = false;
  std::string error;           // why not ok (MuJoCo warning, load error)
  double timestep_s = 0;       // MuJoCo's step, s
  int substeps = 0;            // MuJoCo steps per jumpsweep step
  // State at t_k (N + 1).
  std::vector<std::array<double, 2>> com;   // COM (x, z), m
  std::vector<std::array<double, 3>> q_a;   // active joints (hip, knee, ankle), rad
  // Means over step k (N).
  std::vector<std::array<double, 3>> tau;   // servo (motor) torques, N m
  std::vector<std::array<double, 2>> normal_force;  // heel, toe, N
  // Events and extremes.
  double jump_height_m = 0;                 // z_com(t_f) - z_stand
  double jump_distance_m = 0;               // x_com(t_f) - x_com(0)
  double takeoff_time_s = -1;               // first flight >= 20 ms entered moving up; -1: none
  int jumps = 0;
  std::array<double, 3> peak_torque_Nm{};
  double max_tracking_error_rad = 0;        // max |q - q_ref| over joints and steps
  double max_penetration_m = 0;             // deepest heel or toe below the floor
  double settle_drift_m = 0;                // |x| drift of the ankle while settling, m
  bool spring_engaged = false;
  double engage_time_s = -1;
};

// On a MuJoCo instability the step is halved (up to 3 times); timestep_s
// says which step was used.
MujocoReplay ReplayInMujoco(const RunSpec& spec, const std::vector<double>& free,
                            const MujocoSettings& settings = {});
namespace internal {
// One replay at settings.max_timestep_s.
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
