#include "engine/validate/mujoco_replay.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "engine/dynamics/spring.h"
#include "engine/sim/simulate_double.h"
#include "engine/validate/motor_limits.h"
#include "engine/validate/mujoco_model.h"

namespace jumpsweep::validate {
namespace {

// MuJoCo's active-joint order (tree order: ankle, knee, hip) from ours (hip, knee, ankle).
constexpr int kMjJoint[3] = {5, 4, 3};  // qpos / dof index of joint j = kHip, kKnee, kAnkle
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

}  // namespace

namespace internal {

MujocoReplay ReplayOnce(const RunSpec& spec, const std::vector<double>& free,
                        const MujocoSettings& settings) {
  MujocoReplay out;
  const RobotModel model = spec.Model();
  const SimSettings& sim = spec.sim;
  const int N = sim.NumSteps();
  const double h = sim.dt_s;
  out.substeps = static_cast<int>(std::ceil(h / settings.max_timestep_s - 1e-9));
  out.timestep_s = h / out.substeps;
  out.torque_limited = settings.torque_limited;
  const double ts = out.timestep_s;

  KeepMujocoWarnings();
  std::string error;
  MjModelPtr mp = LoadMjcf(MakeMjcf(model, sim.friction, ts, settings), &error);
  if (!mp) {
    out.error = error;
    return out;
  }
  mjModel* m = mp.get();
  MjDataPtr dp(mj_makeData(m));
  mjData* d = dp.get();
  const int heel = mj_name2id(m, mjOBJ_GEOM, "heel");
  const int toe = mj_name2id(m, mjOBJ_GEOM, "toe");
  const int foot_body = mj_name2id(m, mjOBJ_BODY, "foot");
  const int trunk_body = mj_name2id(m, mjOBJ_BODY, "trunk");

  // The joints' reference: the run's splines in continuous time.
  const JointSplines splines = MakeJointSplines(sim);
  std::array<std::vector<double>, 3> ctrl_pts;
  for (int j = 0; j < 3; ++j) {
    ctrl_pts[j] = splines.ControlPoints(j, sim.q_start, free.data(), sim.q_final);
  }
  const auto q_ref = [&](int j, double t, int order) {
    return splines.basis().Value(ctrl_pts[j], std::clamp(t, 0.0, sim.t_final_s), order);
  };
  const auto set_servo = [&](double t) {
    const double lead = settings.kv_Nms_per_rad / settings.kp_Nm_per_rad;  // s
    for (int j = 0; j < 3; ++j) d->ctrl[j] = q_ref(j, t, 0) + lead * q_ref(j, t, 1);
  };
  // The motor's range at MuJoCo's current joint rates: the servos' clamp
  // when torque-limited (MuJoCo reads actuator_forcerange at every step),
  // and the limit that time_at_limit_s measures against either way.
  std::array<TorqueRange, 3> range{};
  const auto update_range = [&] {
    if (settings.torque_limit_Nm > 0) {
      for (auto& r : range) r = {-settings.torque_limit_Nm, settings.torque_limit_Nm};
    } else {
      range = MotorTorqueRange(spec, {d->qvel[kMjJoint[0]], d->qvel[kMjJoint[1]], d->qvel[kMjJoint[2]]});
    }
    if (!settings.torque_limited) return;
    for (int j = 0; j < 3; ++j) {
      m->actuator_forcerange[2 * j + 0] = range[j].lo;
      m->actuator_forcerange[2 * j + 1] = range[j].hi;
    }
  };

  // Initial state (MODEL.md §4): the squat, foot flat, heel at x = 0, at rest.
  d->qpos[0] = model.heel_m;
  d->qpos[1] = model.d_m;
  d->qpos[2] = 0;
  for (int j = 0; j < 3; ++j) d->qpos[kMjJoint[j]] = sim.q_start[j];

  const auto step = [&]() -> bool {
    mj_step(m, d);
    const std::string w = FirstWarning(d);
    if (!w.empty()) out.error = w;
    return w.empty();
  };

  // Settle: hold q_start so the soft contact reaches its static penetration.
  set_servo(0.0);
  const int settle_steps = static_cast<int>(std::lround(settings.settle_s / ts));
  for (int n = 0; n < settle_steps; ++n) {
    update_range();
    if (!step()) return out;
  }
  out.settle_drift_m = std::abs(d->qpos[0] - model.heel_m);

  const auto record_state = [&](int k) {
    mj_forward(m, d);
    out.com[k] = {d->subtree_com[3 * foot_body + 0], d->subtree_com[3 * foot_body + 2]};
    for (int j = 0; j < 3; ++j) out.q_a[k][j] = d->qpos[kMjJoint[j]];
  };
  const auto track = [&](double t) {
    for (int j = 0; j < 3; ++j) {
      out.tracking_error_rad[j] =
          std::max(out.tracking_error_rad[j], std::abs(d->qpos[kMjJoint[j]] - q_ref(j, t, 0)));
    }
  };

  out.com.resize(N + 1);
  out.q_a.resize(N + 1);
  out.tau.assign(N, {0, 0, 0});
  out.normal_force.assign(N, {0, 0});
  // Per MuJoCo step n: the COM height at its start.
  const int total = N * out.substeps;
  std::vector<double> com_z(total + 1, 0);
  std::vector<mjtNum> qvel(m->nv), jacp(3 * m->nv);
  enum class Spring { kWaiting, kEngaged, kReleased } spring = Spring::kWaiting;
  double rest_length = 0, prev_knee = d->qpos[kMjJoint[kKnee]];
  const double theta0 = model.spring.activation_angle_rad;

  for (int k = 0; k < N; ++k) {
    record_state(k);
    for (int s = 0; s < out.substeps; ++s) {
      const int n = k * out.substeps + s;
      const double t = n * ts;
      track(t);
      set_servo(t);
      update_range();
      // The spring (MODEL.md §3), from MuJoCo's own knee angle.
      const double knee = d->qpos[kMjJoint[kKnee]], ankle = d->qpos[kMjJoint[kAnkle]];
      const SpringState<double> sl = ComputeSpringLength<double>(model, knee, ankle);
      if (model.HasSpring() && spring == Spring::kWaiting &&
          ((n == 0 && knee >= theta0) || (n > 0 && prev_knee < theta0 && knee >= theta0))) {
        spring = Spring::kEngaged;
        rest_length = sl.length;
        out.spring_engaged = true;
        out.engage_time_s = t;
      }
      prev_knee = knee;
      const double T = spring == Spring::kEngaged ? SpringTension(model, sl.length, rest_length) : 0.0;
      for (int j = 0; j < 3; ++j) d->qfrc_applied[kMjJoint[j]] = -T * sl.dl_dqa(j);

      std::copy(d->qvel, d->qvel + m->nv, qvel.begin());  // v at the step's start
      if (!step()) return out;
      // mj_step's forces, contacts, kinematics and COM are those of this
      // step's start state (it integrates after computing them).
      com_z[n] = d->subtree_com[3 * foot_body + 2];
      std::array<double, 2> fn{0, 0};
      for (int i = 0; i < d->ncon; ++i) {
        const mjContact& c = d->contact[i];
        const int side = (c.geom1 == heel || c.geom2 == heel) ? 0 : (c.geom1 == toe || c.geom2 == toe) ? 1 : -1;
        out.max_penetration_m = std::max(out.max_penetration_m, -c.dist);
        if (side < 0) continue;
        mjtNum w[6];  // in the contact frame: normal, then the two tangents
        mj_contactForce(m, d, i, w);
        fn[side] += w[0];
        out.peak_normal_force_N[side] = std::max(out.peak_normal_force_N[side], w[0]);
        out.peak_tangential_force_N[side] =
            std::max(out.peak_tangential_force_N[side], std::hypot(w[1], w[2]));
        if (w[0] < settings.airborne_force_N) continue;
        // Slip: the foot's velocity at the contact point, along the floor (x).
        mj_jac(m, d, jacp.data(), nullptr, c.pos, foot_body);
        double vx = 0;
        for (int i2 = 0; i2 < m->nv; ++i2) vx += jacp[i2] * qvel[i2];
        out.slip_m[side] += std::abs(vx) * ts;
      }
      const bool airborne = fn[0] + fn[1] < settings.airborne_force_N;
      if (spring == Spring::kEngaged && airborne) spring = Spring::kReleased;
      for (int j = 0; j < 3; ++j) {
        const double tau = d->actuator_force[j];
        out.tau[k][j] += tau / out.substeps;
        out.peak_servo_torque_Nm[j] = std::max(out.peak_servo_torque_Nm[j], std::abs(tau));
        // At the limit: clamped (limited), or beyond the range (unlimited).
        const double eps = 1e-9 * std::max(1.0, range[j].hi - range[j].lo);
        const bool at_limit = settings.torque_limited
                                  ? (tau >= range[j].hi - eps || tau <= range[j].lo + eps)
                                  : (tau > range[j].hi || tau < range[j].lo);
        if (at_limit) out.time_at_limit_s[j] += ts;
      }
      out.normal_force[k][0] += fn[0] / out.substeps;
      out.normal_force[k][1] += fn[1] / out.substeps;
    }
  }
  track(sim.t_final_s);
  record_state(N);
  com_z[total] = out.com[N][1];

  // Outcomes.
  const double z_stand = StandingComHeight(model);
  out.jump_height_m = out.com[N][1] - z_stand;
  out.jump_distance_m = out.com[N][0] - out.com[0][0];
  out.performance_m = spec.task == Task::kBroad ? out.jump_distance_m : out.jump_height_m;
  // alpha_trunk: the angle of the trunk's z axis (xmat column 2) from
  // vertical, counter-clockwise in (x, z): z_axis = (-sin a, cos a).
  const mjtNum* R = d->xmat + 9 * trunk_body;
  out.final_trunk_angle_deg = std::atan2(-R[2], R[8]) * kRadToDeg;
  for (int k = 0; k < N; ++k) {
    for (int j = 0; j < 3; ++j) out.peak_torque_Nm[j] = std::max(out.peak_torque_Nm[j], std::abs(out.tau[k][j]));
  }
  out.max_tracking_error_rad =
      *std::max_element(out.tracking_error_rad.begin(), out.tracking_error_rad.end());
  // Flights, as the engine counts them (MODEL.md §7), on its grid of h:
  // step k is airborne when heel and toe carry no load over it (their mean
  // normal force below airborne_force_N). Per MuJoCo step the soft contact
  // flickers at lift-off and touchdown (contacts of well under 1 N coming
  // and going for tens of us), which would count as dozens of flights.
  const FeasibilityLimits lim = spec.limits;
  const auto grid_airborne = [&](int k) {
    return out.normal_force[k][0] + out.normal_force[k][1] < settings.airborne_force_N;
  };
  for (int k = 0; k < N;) {
    if (!grid_airborne(k)) {
      ++k;
      continue;
    }
    int end = k;
    while (end < N && grid_airborne(end)) ++end;
    const int n = k * out.substeps;
    Flight fl;
    fl.takeoff_time_s = k * h;
    fl.duration_s = (end - k) * h;
    fl.takeoff_vz_mps = (com_z[n + 1] - com_z[n]) / ts;  // COM velocity at t_k
    fl.unweighting = fl.takeoff_vz_mps <= 0.0;
    fl.jump = !fl.unweighting && fl.duration_s >= lim.min_flight_s - 1e-9;
    out.jumps += fl.jump;
    out.unweightings += fl.unweighting;
    out.touchdowns += end < N;
    if (fl.jump && out.takeoff_time_s < 0) out.takeoff_time_s = fl.takeoff_time_s;
    out.flights.push_back(fl);
    k = end;
  }
  out.ok = true;
  return out;
}

}  // namespace internal

ReplayComparison CompareReplay(const RunSpec& spec, const Trajectory<double>& tr,
                               const MotionSummary& summary, const MujocoReplay& replay) {
  ReplayComparison c;
  const bool broad = spec.task == Task::kBroad;
  c.jump_height_m = summary.jump_height_m;
  c.mujoco_jump_height_m = replay.jump_height_m;
  c.performance_m = summary.performance;
  c.mujoco_performance_m = broad ? replay.jump_distance_m : replay.jump_height_m;
  c.takeoff_time_s = summary.takeoff_time_s;
  c.mujoco_takeoff_time_s = replay.takeoff_time_s;
  c.peak_torque_Nm = summary.peak_torque_Nm;
  c.mujoco_peak_torque_Nm = replay.peak_torque_Nm;
  c.max_tracking_error_rad = replay.max_tracking_error_rad;
  c.max_penetration_m = replay.max_penetration_m;
  const int N = std::min<int>(tr.num_steps, static_cast<int>(replay.tau.size()));
  const double h = tr.dt_s;
  // Stance: before the earlier of the two take-offs (all steps if neither jumps).
  int stance = N;
  if (summary.takeoff_time_s >= 0) stance = std::min(stance, static_cast<int>(std::lround(summary.takeoff_time_s / h)));
  if (replay.takeoff_time_s >= 0) stance = std::min(stance, static_cast<int>(std::floor(replay.takeoff_time_s / h)));
  for (int j = 0; j < 3; ++j) {
    double all = 0, st = 0;
    for (int k = 0; k < N; ++k) {
      const double e = replay.tau[k][j] - tr.tau[k](j);
      all += e * e;
      if (k < stance) st += e * e;
    }
    c.torque_rms_diff_Nm[j] = N > 0 ? std::sqrt(all / N) : 0;
    c.stance_torque_rms_diff_Nm[j] = stance > 0 ? std::sqrt(st / stance) : 0;
  }
  return c;
}

}  // namespace jumpsweep::validate
