#include "engine/validate/mujoco_replay.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <memory>
#include <sstream>

#include "engine/dynamics/spring.h"
#include "engine/sim/simulate_double.h"

namespace jumpsweep::validate {
namespace {

// MuJoCo reports warnings through a global hook; keep the last one (the
// replay is judged by the warning counters in mjData) instead of printing.
thread_local std::string last_warning;
void KeepWarning(const char* msg) { last_warning = msg ? msg : ""; }

const char* const kWarningNames[mjNWARNING] = {
    "near-singular inertia", "contact list full", "constraint list full", "visual geoms full",
    "bad qpos",              "bad qvel",          "bad qacc",             "bad ctrl"};

// MuJoCo's active-joint order (tree order: ankle, knee, hip) from ours (hip, knee, ankle).
constexpr int kMjJoint[3] = {5, 4, 3};  // qpos / dof index of joint j = kHip, kKnee, kAnkle

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

std::unique_ptr<mjModel, ModelDeleter> LoadFromString(const std::string& xml, std::string* error) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "leg.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    *error = "MuJoCo: cannot create the in-memory model file";
    return nullptr;
  }
  const int i = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char err[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), err, sizeof(err));
  mj_deleteVFS(vfs.get());
  if (!m) *error = std::string("MuJoCo: ") + err;
  return std::unique_ptr<mjModel, ModelDeleter>(m);
}

// The first warning MuJoCo counted, or "".
std::string FirstWarning(const mjData* d) {
  for (int w = 0; w < mjNWARNING; ++w) {
    if (d->warning[w].number > 0) {
      return std::string("MuJoCo warning: ") + kWarningNames[w] + " (" + last_warning + ")";
    }
  }
  return "";
}

}  // namespace

std::string MakeMjcf(const RobotModel& model, double friction, double timestep_s,
                     const MujocoSettings& s) {
  std::ostringstream o;
  o << std::setprecision(17);
  const double r = s.contact_radius_m;
  // One link's inertial: COM (x, 0, z) in the link frame, I_yy = I about the COM.
  const auto inertial = [&](int link) {
    const double I = model.inertia_kgm2[link];
    o << "<inertial pos=\"" << model.com_local_m[link][0] << " 0 " << model.com_local_m[link][1]
      << "\" mass=\"" << model.mass_kg[link] << "\" diaginertia=\"" << I << " " << I << " " << I
      << "\"/>\n";
  };
  o << "<mujoco model=\"jumpsweep_leg\">\n"
    << "<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
    << "<option timestep=\"" << timestep_s << "\" gravity=\"0 0 " << -model.gravity_mps2
    << "\" integrator=\"Euler\" cone=\"pyramidal\" iterations=\"200\" tolerance=\"1e-12\"/>\n"
    << "<default><geom contype=\"0\" conaffinity=\"0\" condim=\"3\" friction=\"" << friction
    << " 0 0\" solref=\"" << s.contact_timeconst_s << " " << s.contact_dampratio
    << "\" solimp=\"0.9 0.95 0.001\"/>"
    << "<joint limited=\"false\" damping=\"0\" armature=\"0\"/></default>\n"
    << "<worldbody>\n"
    << "<geom name=\"floor\" type=\"plane\" size=\"10 10 0.1\" contype=\"1\" conaffinity=\"1\"/>\n"
    // The foot: the floating base, angle counter-clockwise in (x, z) = about -y.
    << "<body name=\"foot\" pos=\"0 0 0\">\n"
    << "<joint name=\"base_x\" type=\"slide\" axis=\"1 0 0\"/>\n"
    << "<joint name=\"base_z\" type=\"slide\" axis=\"0 0 1\"/>\n"
    << "<joint name=\"base_rot\" type=\"hinge\" axis=\"0 -1 0\"/>\n";
  inertial(kFoot);
  // Heel and toe: spheres whose lowest point is (-+e/2, -d) in the foot frame.
  o << "<geom name=\"heel\" type=\"sphere\" size=\"" << r << "\" pos=\"" << -model.e_m / 2 << " 0 "
    << -model.d_m + r << "\" contype=\"1\" conaffinity=\"1\"/>\n"
    << "<geom name=\"toe\" type=\"sphere\" size=\"" << r << "\" pos=\"" << model.e_m / 2 << " 0 "
    << -model.d_m + r << "\" contype=\"1\" conaffinity=\"1\"/>\n"
    // Hinges about +y: the hinge angle is the MODEL.md joint angle.
    << "<body name=\"calf\" pos=\"0 0 0\">\n<joint name=\"ankle\" type=\"hinge\" axis=\"0 1 0\"/>\n";
  inertial(kCalf);
  o << "<body name=\"thigh\" pos=\"0 0 " << model.c_m
    << "\">\n<joint name=\"knee\" type=\"hinge\" axis=\"0 1 0\"/>\n";
  inertial(kThigh);
  o << "<body name=\"trunk\" pos=\"0 0 " << model.b_m
    << "\">\n<joint name=\"hip\" type=\"hinge\" axis=\"0 1 0\"/>\n";
  inertial(kTrunk);
  o << "</body>\n</body>\n</body>\n</body>\n</worldbody>\n<actuator>\n";
  // Servos: force = kp ctrl - kp q - kv qdot, with ctrl = q_ref + (kv/kp) qdot_ref.
  for (const char* j : {"hip", "knee", "ankle"}) {
    o << "<general name=\"" << j << "\" joint=\"" << j << "\" gainprm=\"" << s.kp_Nm_per_rad
      << "\" biastype=\"affine\" biasprm=\"0 " << -s.kp_Nm_per_rad << " " << -s.kv_Nms_per_rad
      << "\"/>\n";
  }
  o << "</actuator>\n</mujoco>\n";
  return o.str();
}

MujocoReplay ReplayInMujoco(const RunSpec& spec, const std::vector<double>& free,
                            const MujocoSettings& settings) {
  // The explicit servo is stable only below a step set by the smallest
  // effective joint inertia, which depends on the masses and the posture:
  // on an instability (MuJoCo's bad-qacc warning) halve the step, at most
  // kMaxHalvings times.
  constexpr int kMaxHalvings = 3;
  MujocoSettings s = settings;
  MujocoReplay out;
  for (int i = 0; i <= kMaxHalvings; ++i, s.max_timestep_s /= 2) {
    out = internal::ReplayOnce(spec, free, s);
    if (out.ok || out.error.find("bad q") == std::string::npos) break;
  }
  return out;
}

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
  const double ts = out.timestep_s;

  mju_user_warning = KeepWarning;
  last_warning.clear();
  std::string error;
  auto m = LoadFromString(MakeMjcf(model, sim.friction, ts, settings), &error);
  if (!m) {
    out.error = error;
    return out;
  }
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
  const int heel = mj_name2id(m.get(), mjOBJ_GEOM, "heel");
  const int toe = mj_name2id(m.get(), mjOBJ_GEOM, "toe");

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

  // Initial state (MODEL.md §4): the squat, foot flat, heel at x = 0, at rest.
  d->qpos[0] = model.e_m / 2;
  d->qpos[1] = model.d_m;
  d->qpos[2] = 0;
  for (int j = 0; j < 3; ++j) d->qpos[kMjJoint[j]] = sim.q_start[j];

  // Per MuJoCo step: the contact normal forces (heel, toe) of the step.
  const auto contact_forces = [&](std::array<double, 2>* f) {
    *f = {0, 0};
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      mjtNum w[6];
      mj_contactForce(m.get(), d.get(), i, w);
      const int side = (c.geom1 == heel || c.geom2 == heel) ? 0 : (c.geom1 == toe || c.geom2 == toe) ? 1 : -1;
      if (side >= 0) (*f)[side] += w[0];
      out.max_penetration_m = std::max(out.max_penetration_m, -c.dist);
    }
  };
  const auto step = [&]() -> bool {
    mj_step(m.get(), d.get());
    const std::string w = FirstWarning(d.get());
    if (!w.empty()) out.error = w;
    return w.empty();
  };

  // Settle: hold q_start so the soft contact reaches its static penetration.
  set_servo(0.0);
  const int settle_steps = static_cast<int>(std::lround(settings.settle_s / ts));
  for (int n = 0; n < settle_steps; ++n) {
    if (!step()) return out;
  }
  out.settle_drift_m = std::abs(d->qpos[0] - model.e_m / 2);
  out.max_penetration_m = 0;

  const auto record_state = [&](int k) {
    mj_forward(m.get(), d.get());
    out.com[k] = {d->subtree_com[3 * 1 + 0], d->subtree_com[3 * 1 + 2]};
    for (int j = 0; j < 3; ++j) {
      out.q_a[k][j] = d->qpos[kMjJoint[j]];
      out.max_tracking_error_rad =
          std::max(out.max_tracking_error_rad, std::abs(out.q_a[k][j] - q_ref(j, k * h, 0)));
    }
  };

  out.com.resize(N + 1);
  out.q_a.resize(N + 1);
  out.tau.assign(N, {0, 0, 0});
  out.normal_force.assign(N, {0, 0});
  // Per MuJoCo step n: airborne, and the COM height at its start.
  const int total = N * out.substeps;
  std::vector<char> airborne(total, 0);
  std::vector<double> com_z(total + 1, 0);
  enum class Spring { kWaiting, kEngaged, kReleased } spring = Spring::kWaiting;
  double rest_length = 0, prev_knee = d->qpos[kMjJoint[kKnee]];
  const double theta0 = model.spring.activation_angle_rad;

  for (int k = 0; k < N; ++k) {
    record_state(k);
    for (int s = 0; s < out.substeps; ++s) {
      const int n = k * out.substeps + s;
      const double t = n * ts;
      set_servo(t);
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

      if (!step()) return out;
      // mj_step's forces and COM are those of this step's start state.
      com_z[n] = d->subtree_com[3 * 1 + 2];
      std::array<double, 2> f;
      contact_forces(&f);
      airborne[n] = f[0] + f[1] < settings.airborne_force_N;
      if (spring == Spring::kEngaged && airborne[n]) spring = Spring::kReleased;
      for (int j = 0; j < 3; ++j) out.tau[k][j] += d->actuator_force[j] / out.substeps;
      out.normal_force[k][0] += f[0] / out.substeps;
      out.normal_force[k][1] += f[1] / out.substeps;
    }
  }
  record_state(N);
  com_z[total] = out.com[N][1];

  // Outcomes, by the rules of MODEL.md §7 for flights.
  const double z_stand = StandingComHeight(model);
  out.jump_height_m = out.com[N][1] - z_stand;
  out.jump_distance_m = out.com[N][0] - out.com[0][0];
  for (int k = 0; k < N; ++k) {
    for (int j = 0; j < 3; ++j) out.peak_torque_Nm[j] = std::max(out.peak_torque_Nm[j], std::abs(out.tau[k][j]));
  }
  const FeasibilityLimits lim = LimitsOf(spec);
  for (int n = 0; n < total;) {
    if (!airborne[n]) {
      ++n;
      continue;
    }
    int end = n;
    while (end < total && airborne[end]) ++end;
    const double vz = (com_z[n + 1] - com_z[n]) / ts;  // COM velocity entering the flight, m/s
    if (vz > 0 && (end - n) * ts >= lim.min_flight_s - 1e-9) {
      ++out.jumps;
      if (out.takeoff_time_s < 0) out.takeoff_time_s = n * ts;
    }
    n = end;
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
