#include "engine/validate/validation.h"

#include <cmath>

#include "engine/sim/simulate_double.h"
#include "engine/spec/run_motion.h"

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

std::optional<double> AsDouble(const store::Value& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<int64_t>(&v)) return static_cast<double>(*i);
  return std::nullopt;
}

std::string AsText(const store::Value& v) {
  return std::holds_alternative<std::nullptr_t>(v) ? "" : store::ValueToString(v);
}

}  // namespace

RunValidation ValidateMotion(const std::string& key, const RunSpec& spec,
                             const std::vector<double>& free, double source_performance_m,
                             const ValidateOptions& options) {
  RunValidation v;
  v.key = key;
  v.source_performance_m = source_performance_m;
  // Step-size convergence: each step, then the ladder's verdict over them
  // (the row "ladder": feasible at every step and J_perf within
  // limits.step_drift of its value at h, i.e. converged).
  const StepStudy study = StepSizeStudy(spec, free, options.divisors);
  for (const Resimulation& r : study.steps) v.rows.push_back(RowOf(r));
  {
    const LadderJudgement& l = study.ladder;
    ValidationRow row;
    row.scenario = "ladder";
    row.kind = "step";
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
                   {"step_drift_limit", LimitsOf(spec).step_drift},
                   {"divisors", l.divisors}};
    v.rows.push_back(row);
  }
  // Robustness to the uncertain parameters.
  if (options.robustness) {
    for (const auto& [name, s] : RobustnessScenarios(spec, options.robust)) {
      v.rows.push_back(RowOf(Resimulate(name, "robust", s, free)));
    }
  }
  // Replay in MuJoCo, compared with jumpsweep's own simulation at h.
  if (options.mujoco) {
    const RobotModel model = spec.Model();
    const Trajectory<double> tr = SimulateMotion(spec, free);
    const MotionSummary summary = Summarize(spec, model, tr);
    const MujocoReplay mj = ReplayInMujoco(spec, free, options.mujoco_settings);
    ValidationRow row;
    row.scenario = "mujoco";
    row.kind = "mujoco";
    row.dt_s = spec.sim.dt_s;
    row.ok = mj.ok;
    row.error = mj.error;
    if (mj.ok) {
      const ReplayComparison c = CompareReplay(spec, tr, summary, mj);
      row.performance_m = c.mujoco_performance_m;
      row.jump_height_m = c.mujoco_jump_height_m;
      row.takeoff_time_s = c.mujoco_takeoff_time_s;
      // jumpsweep's discretization error in the torques is first order too
      // (an impact's impulse over one step is a torque ~ 1/h): compare with
      // jumpsweep at h/4 as well, its torques averaged back onto the h grid.
      RunSpec fine = spec;
      fine.sim.dt_s = spec.sim.dt_s / 4;
      const Trajectory<double> tr4 = SimulateMotion(fine, free);
      std::array<double, 3> rms4{};
      const int N = std::min<int>(tr.num_steps, static_cast<int>(mj.tau.size()));
      for (int k = 0; k < N && tr4.ok; ++k) {
        for (int j = 0; j < 3; ++j) {
          double mean = 0;
          for (int i = 0; i < 4; ++i) mean += tr4.tau[4 * k + i](j) / 4;
          rms4[j] += (mj.tau[k][j] - mean) * (mj.tau[k][j] - mean) / N;
        }
      }
      for (double& x : rms4) x = std::sqrt(x);
      const MujocoSettings& ms = options.mujoco_settings;
      row.details = {{"jumpsweep_performance_m", c.performance_m},
                     {"jumpsweep_takeoff_time_s", c.takeoff_time_s},
                     {"torque_rms_diff_Nm", c.torque_rms_diff_Nm},
                     {"stance_torque_rms_diff_Nm", c.stance_torque_rms_diff_Nm},
                     {"torque_rms_diff_h4_Nm", tr4.ok ? json(rms4) : json(nullptr)},
                     {"peak_torque_Nm", c.mujoco_peak_torque_Nm},
                     {"jumpsweep_peak_torque_Nm", c.peak_torque_Nm},
                     {"max_tracking_error_rad", c.max_tracking_error_rad},
                     {"max_penetration_m", c.max_penetration_m},
                     {"jumps", mj.jumps},
                     {"spring_engage_time_s", mj.spring_engaged ? json(mj.engage_time_s) : json(nullptr)},
                     {"jumpsweep_spring_engage_time_s",
                      tr.engages ? json(tr.engage_time_s) : json(nullptr)},
                     {"timestep_s", mj.timestep_s},
                     {"kp_Nm_per_rad", ms.kp_Nm_per_rad},
                     {"kv_Nms_per_rad", ms.kv_Nms_per_rad},
                     {"contact_timeconst_s", ms.contact_timeconst_s},
                     {"contact_dampratio", ms.contact_dampratio}};
    }
    v.rows.push_back(row);
  }
  return v;
}

std::optional<StoredRun> LoadStoredRun(const store::Database& db, const std::string& key,
                                       std::string* why) {
  store::Statement st(db,
                      "SELECT r.status, r.spec_json, s.free_points_json, s.performance_m "
                      "FROM runs AS r LEFT JOIN results AS s ON s.run_key = r.key WHERE r.key = ?");
  st.Bind(1, key);
  if (!st.Step()) {
    *why = "no run " + key;
    return std::nullopt;
  }
  StoredRun r;
  r.key = key;
  r.status = st.ColumnText(0);
  const json points = json::parse(st.ColumnText(2), nullptr, /*allow_exceptions=*/false);
  if (!points.is_array() || points.empty() || st.IsNull(3)) {
    *why = "run " + key.substr(0, 12) + " (" + r.status + ") has no stored motion";
    return std::nullopt;
  }
  r.spec = ResolveRunSpec(json::parse(st.ColumnText(1)));
  r.free_points = points.get<std::vector<double>>();
  r.performance_m = st.ColumnDouble(3);
  if (r.free_points.size() != static_cast<size_t>(3 * r.spec.sim.layout.num_free)) {
    *why = "run " + key.substr(0, 12) + ": stored free points do not match its spline layout";
    return std::nullopt;
  }
  return r;
}

void WriteValidation(store::Store& store, const RunValidation& v, const std::string& engine_version,
                     const std::string& git_commit) {
  store::Database& db = store.db();
  store::Transaction tx(db);
  store::Statement del(db, "DELETE FROM validation WHERE run_key = ?");
  del.Bind(1, v.key).Run();
  store::Statement ins(
      db,
      "INSERT INTO validation (run_key, scenario, kind, dt_s, status, error, performance_m, "
      "jump_height_m, takeoff_time_s, feasible, violations_json, details_json, "
      "source_performance_m, engine_version, git_commit, created_at) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  const double now = store::NowUnix();
  for (const ValidationRow& r : v.rows) {
    ins.Reset();
    ins.Bind(1, v.key).Bind(2, r.scenario).Bind(3, r.kind).Bind(4, r.dt_s);
    ins.Bind(5, r.ok ? "ok" : "failed").BindTextOrNull(6, r.error);
    // A failed MuJoCo replay has no outcome; a failed jumpsweep re-simulation
    // keeps its partial outcome but is judged infeasible (MODEL.md §7).
    const bool has_outcome = r.ok || r.kind != "mujoco";
    if (has_outcome) {
      ins.Bind(7, r.performance_m).Bind(8, r.jump_height_m);
    } else {
      ins.BindNull(7).BindNull(8);
    }
    if (has_outcome && r.takeoff_time_s >= 0) ins.Bind(9, r.takeoff_time_s);
    else ins.BindNull(9);
    if (r.feasible) ins.Bind(10, *r.feasible ? 1 : 0);
    else ins.BindNull(10);
    ins.Bind(11, json(r.violations).dump()).Bind(12, r.details.dump());
    ins.Bind(13, v.source_performance_m).BindTextOrNull(14, engine_version);
    ins.BindTextOrNull(15, git_commit).Bind(16, now);
    ins.Run();
  }
  tx.Commit();
}

std::vector<ValidationRow> ReadValidation(const store::Store& store, const std::string& key,
                                          double* source_performance_m) {
  const store::Table t = store.Select(
      "SELECT scenario, kind, dt_s, status, error, performance_m, jump_height_m, takeoff_time_s, "
      "feasible, violations_json, details_json, source_performance_m FROM validation "
      "WHERE run_key = ? ORDER BY rowid",
      {store::Value(key)});
  std::vector<ValidationRow> rows;
  for (const auto& c : t.rows) {
    ValidationRow r;
    r.scenario = AsText(c[0]);
    r.kind = AsText(c[1]);
    r.dt_s = AsDouble(c[2]).value_or(0);
    r.ok = AsText(c[3]) == "ok";
    r.error = AsText(c[4]);
    r.performance_m = AsDouble(c[5]).value_or(std::nan(""));
    r.jump_height_m = AsDouble(c[6]).value_or(std::nan(""));
    r.takeoff_time_s = AsDouble(c[7]).value_or(-1);
    if (const auto f = AsDouble(c[8])) r.feasible = *f != 0;
    const json viol = json::parse(AsText(c[9]), nullptr, false);
    if (viol.is_array()) r.violations = viol.get<std::vector<std::string>>();
    const json det = json::parse(AsText(c[10]), nullptr, false);
    if (det.is_object()) r.details = det;
    if (source_performance_m) *source_performance_m = AsDouble(c[11]).value_or(std::nan(""));
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace jumpsweep::validate
