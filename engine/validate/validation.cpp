#include "engine/validate/validation.h"

#include <algorithm>
#include <cmath>

#include "engine/sim/simulate_double.h"
#include "engine/spec/run_motion.h"
#include "engine/store/stored_input.h"
#include "engine/validate/motor_limits.h"

namespace jumpsweep::validate {
namespace {

using nlohmann::json;

ValidationRow RowOf(const Resimulation& r) {
  ValidationRow row;
  row.scenario = r.scenario;
  row.kind = r.kind;
  row.dt_s = r.spec.sim.dt_s;
  row.ok = r.ok;
  row.error = r.error;
  const MotionSummary& s = r.summary;
  row.performance_m = s.performance;
  row.jump_height_m = s.jump_height_m;
  row.takeoff_time_s = s.takeoff_time_s;
  row.feasible = r.feasible;
  row.violations = r.violations;
  row.details = {{"torque_ratio", s.feasibility.torque_ratio},
                 {"velocity_ratio", s.feasibility.velocity_ratio},
                 {"final_trunk_angle_deg", s.feasibility.final_trunk_angle_deg},
                 {"max_penetration_m", s.feasibility.max_penetration_m},
                 {"jumps", s.jumps},
                 {"unweightings", s.unweightings},
                 {"peak_torque_Nm", s.peak_torque_Nm},
                 {"max_touchdown_speed_mps", s.max_touchdown_speed_mps},
                 {"touchdowns", TouchdownsJson(s)}};
  return row;
}


constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// RMS over jumpsweep's steps of (tau_mujoco - tau_jumpsweep at h/4, averaged
// back onto the h grid) per joint, N m; nullopt if the h/4 simulation failed.
// jumpsweep's discretization error in the torques is first order too (an
// impact's impulse over one step is a torque ~ 1/h), so the replay is also
// compared with jumpsweep at h/4.
std::optional<std::array<double, 3>> TorqueRmsAtQuarterStep(const RunSpec& spec,
                                                             const std::vector<double>& free,
                                                             const MujocoReplay& mj) {
  RunSpec fine = spec;
  fine.sim.dt_s = spec.sim.dt_s / 4;
  const Trajectory<double> tr4 = SimulateMotion(fine, free);
  if (!tr4.ok) return std::nullopt;
  std::array<double, 3> rms{};
  const int N = std::min<int>(tr4.num_steps / 4, static_cast<int>(mj.tau.size()));
  for (int k = 0; k < N; ++k) {
    for (int j = 0; j < 3; ++j) {
      double mean = 0;
      for (int i = 0; i < 4; ++i) mean += tr4.tau[4 * k + i](j) / 4;
      rms[j] += (mj.tau[k][j] - mean) * (mj.tau[k][j] - mean) / N;
    }
  }
  for (double& x : rms) x = std::sqrt(x);
  return rms;
}

// The servos' force limit of a torque-limited replay: the override, else the
// motor's range at rest (the largest magnitude over the joints), N m.
double ServoLimitOf(const RunSpec& spec, const MujocoSettings& s) {
  if (s.torque_limit_Nm > 0) return s.torque_limit_Nm;
  double out = 0;
  for (const TorqueRange& r : MotorTorqueRange(spec, {0, 0, 0})) out = std::max({out, -r.lo, r.hi});
  return out;
}

// One MuJoCo row: the replay `mj` against jumpsweep's simulation at h.
ValidationRow ReplayRow(const std::string& scenario, const RunSpec& spec,
                        const std::vector<double>& free, const MujocoReplay& mj,
                        const Trajectory<double>& tr, const MotionSummary& summary,
                        double comparison_m, const ValidateOptions& options) {
  ValidationRow row;
  row.scenario = scenario;
  row.kind = ValidationKind::kMujoco;
  row.dt_s = spec.sim.dt_s;
  row.ok = mj.ok;
  row.error = mj.error;
  ReplayColumns rc;
  const MujocoSettings& ms = options.mujoco_settings;
  if (mj.torque_limited) rc.servo_torque_limit_Nm = ServoLimitOf(spec, ms);
  rc.comparison_performance_m = comparison_m;
  rc.timestep_s = mj.timestep_s;
  rc.step_change_m = mj.step_change_m;
  if (mj.torque_limited) {
    const Verdict v = JudgeReplay(spec, mj, comparison_m, options.verdict);
    rc.performed = v.performed;
    rc.verdict = v.Text();
  }
  if (mj.ok) {
    rc.performance_gap = comparison_m != 0 ? mj.performance_m / comparison_m - 1 : NAN;
    rc.at_limit_s = mj.time_at_limit_s;
    for (int j = 0; j < 3; ++j) rc.tracking_error_deg[j] = mj.tracking_error_rad[j] * kRadToDeg;
    rc.peak_normal_N = mj.peak_normal_force_N;
    rc.peak_tangential_N = mj.peak_tangential_force_N;
    for (int c = 0; c < 2; ++c) rc.slip_mm[c] = mj.slip_m[c] * 1000;
    rc.final_trunk_angle_deg = mj.final_trunk_angle_deg;
    rc.flights = static_cast<int>(mj.flights.size());
    rc.jumps = mj.jumps;
    rc.unweightings = mj.unweightings;
    rc.touchdowns = mj.touchdowns;

    const ReplayComparison c = CompareReplay(spec, tr, summary, mj);
    row.performance_m = c.mujoco_performance_m;
    row.jump_height_m = c.mujoco_jump_height_m;
    row.takeoff_time_s = c.mujoco_takeoff_time_s;
    const auto rms4 = TorqueRmsAtQuarterStep(spec, free, mj);
    json flights = json::array();
    for (const Flight& f : mj.flights) {
      flights.push_back({{"takeoff_time_s", f.takeoff_time_s},
                         {"duration_s", f.duration_s},
                         {"takeoff_vz_mps", f.takeoff_vz_mps},
                         {"kind", f.jump ? "jump" : (f.unweighting ? "unweighting" : "hop")}});
    }
    row.details = {{"jumpsweep_performance_m", c.performance_m},
                   {"jumpsweep_takeoff_time_s", c.takeoff_time_s},
                   {"torque_rms_diff_Nm", c.torque_rms_diff_Nm},
                   {"stance_torque_rms_diff_Nm", c.stance_torque_rms_diff_Nm},
                   {"torque_rms_diff_h4_Nm", rms4 ? json(*rms4) : json(nullptr)},
                   {"peak_torque_Nm", c.mujoco_peak_torque_Nm},
                   {"servo_peak_torque_Nm", mj.peak_servo_torque_Nm},
                   {"jumpsweep_peak_torque_Nm", c.peak_torque_Nm},
                   {"max_tracking_error_rad", c.max_tracking_error_rad},
                   {"max_penetration_m", c.max_penetration_m},
                   {"jumps", mj.jumps},
                   {"flights", flights},
                   {"spring_engage_time_s", mj.spring_engaged ? json(mj.engage_time_s) : json(nullptr)},
                   {"jumpsweep_spring_engage_time_s",
                    tr.engages ? json(tr.engage_time_s) : json(nullptr)}};
  }
  row.details.update({{"timestep_s", mj.timestep_s},
                      {"halvings", mj.halvings},
                      {"step_tolerance_m", ms.step_tolerance_m},
                      {"max_timestep_s", ms.max_timestep_s},
                      {"kp_Nm_per_rad", ms.kp_Nm_per_rad},
                      {"kv_Nms_per_rad", ms.kv_Nms_per_rad},
                      {"contact_timeconst_s", ms.contact_timeconst_s},
                      {"contact_dampratio", ms.contact_dampratio},
                      {"torque_limited", mj.torque_limited}});
  if (mj.torque_limited) {
    row.details["verdict_max_tracking_error_deg"] = options.verdict.max_tracking_error_deg;
    row.details["verdict_value_tolerance"] = options.verdict.value_tolerance;
    row.details["verdict_trunk_angle_deg"] = spec.limits.trunk_angle_deg;
  }
  row.replay = rc;
  return row;
}

}  // namespace

double ComparisonValue(const StoredRun& run) {
  return run.nominal_performance_m.value_or(run.performance_m);
}

RunValidation ValidateMotion(const StoredRun& run, const ValidateOptions& options) {
  const RunSpec& spec = run.spec;
  const std::vector<double>& free = run.free_points;
  RunValidation v;
  v.key = run.key;
  v.source_performance_m = run.performance_m;
  v.comparison_performance_m = ComparisonValue(run);
  // Step-size convergence: each step, then the ladder's verdict over them
  // (the row "ladder": feasible at every step and J_perf within
  // limits.step_drift of its value at h, i.e. converged).
  const StepStudy study = StepSizeStudy(spec, free, options.divisors);
  for (const Resimulation& r : study.steps) v.rows.push_back(RowOf(r));
  {
    const LadderJudgement& l = study.ladder;
    ValidationRow row;
    row.scenario = "ladder";
    row.kind = ValidationKind::kStep;
    row.dt_s = spec.sim.dt_s;
    row.ok = l.simulated;
    row.error = l.error;
    row.performance_m = l.performance;
    row.jump_height_m = l.steps.front().jump_height_m;
    row.takeoff_time_s = l.steps.front().takeoff_time_s;
    row.feasible = l.feasible;
    row.violations = l.violations;
    row.details = {{"converged", l.feasible},
                   {"drift", l.drift},
                   {"drift_step", StepName(l.drift_divisor)},
                   {"step_drift_limit", spec.limits.step_drift},
                   {"divisors", l.divisors}};
    v.rows.push_back(row);
  }
  // Robustness to the uncertain parameters.
  if (options.robustness) {
    for (const auto& [name, s] : RobustnessScenarios(spec, options.robust)) {
      v.rows.push_back(RowOf(Resimulate(name, ValidationKind::kRobust, s, free)));
    }
  }
  // Replays in MuJoCo, torque-limited then unlimited, each compared with
  // jumpsweep's own simulation at h.
  if (options.mujoco) {
    const RobotModel model = spec.Model();
    const Trajectory<double> tr = SimulateMotion(spec, free);
    const MotionSummary summary = Summarize(spec, model, tr);
    for (const bool limited : {true, false}) {
      MujocoSettings ms = options.mujoco_settings;
      ms.torque_limited = limited;
      const MujocoReplay mj = ReplayInMujoco(spec, free, ms);
      v.rows.push_back(ReplayRow(limited ? kMujocoLimited : kMujocoUnlimited, spec, free, mj, tr,
                                 summary, v.comparison_performance_m, options));
    }
  }
  return v;
}

}  // namespace jumpsweep::validate
