// Validations: the `validation` table's rows, written and read back
// (validations.h).
#include "engine/store/validations.h"

#include <cmath>

#include "engine/sweep/strict_json.h"

namespace jumpsweep::store {

using nlohmann::json;

const char* ValidationStatusName(bool ok) { return ok ? "ok" : "failed"; }

bool IsValidationOk(const std::string& status_text) { return status_text == ValidationStatusName(true); }

namespace {

// The MuJoCo columns of schema 10, in the order they are bound and read.
const char* const kReplayColumns =
    "servo_torque_limit_Nm, comparison_performance_m, performance_gap, at_limit_hip_s, "
    "at_limit_knee_s, at_limit_ankle_s, tracking_error_hip_deg, tracking_error_knee_deg, "
    "tracking_error_ankle_deg, peak_normal_heel_N, peak_normal_toe_N, peak_tangential_heel_N, "
    "peak_tangential_toe_N, slip_heel_mm, slip_toe_mm, final_trunk_angle_deg, flights, jumps, "
    "unweightings, touchdowns, mujoco_timestep_s, step_change_m, performed, verdict";
constexpr int kNumReplayColumns = 24;

// Binds `rc` to columns first .. first + 23; a replay without an outcome
// (ok = false) keeps only its limit, comparison value, step and verdict.
void BindReplay(Statement& st, int first, const ValidationRow& row) {
  int i = first;
  const auto num = [&](double x, bool known) {
    if (known && std::isfinite(x)) st.Bind(i, x);
    else st.BindNull(i);
    ++i;
  };
  if (!row.replay) {
    for (int k = 0; k < kNumReplayColumns; ++k) st.BindNull(first + k);
    return;
  }
  const ReplayColumns& rc = *row.replay;
  const bool out = row.ok;
  num(rc.servo_torque_limit_Nm.value_or(NAN), rc.servo_torque_limit_Nm.has_value());
  num(rc.comparison_performance_m, true);
  num(rc.performance_gap, out);
  for (double x : rc.at_limit_s) num(x, out);
  for (double x : rc.tracking_error_deg) num(x, out);
  for (double x : rc.peak_normal_N) num(x, out);
  for (double x : rc.peak_tangential_N) num(x, out);
  for (double x : rc.slip_mm) num(x, out);
  num(rc.final_trunk_angle_deg, out);
  for (int x : {rc.flights, rc.jumps, rc.unweightings, rc.touchdowns}) {
    if (out) st.Bind(i, x);
    else st.BindNull(i);
    ++i;
  }
  num(rc.timestep_s, rc.timestep_s > 0);
  num(rc.step_change_m, true);
  if (rc.performed) st.Bind(i, *rc.performed ? 1 : 0);
  else st.BindNull(i);
  ++i;
  st.BindTextOrNull(i, rc.verdict);
}

}  // namespace

void Validations::Write(const RunValidation& v, const std::string& engine_version,
                        const std::string& git_commit) {
  Database& db = store_.db();
  Transaction tx(db);
  Statement del(db, "DELETE FROM validation WHERE run_key = ?");
  del.Bind(1, v.key).Run();
  std::string marks;
  for (int k = 0; k < 16 + kNumReplayColumns; ++k) marks += k ? ", ?" : "?";
  Statement ins(
      db,
      std::string("INSERT INTO validation (run_key, scenario, kind, dt_s, status, error, performance_m, "
                  "jump_height_m, takeoff_time_s, feasible, violations_json, details_json, "
                  "source_performance_m, engine_version, git_commit, created_at, ") +
          kReplayColumns + ") VALUES (" + marks + ")");
  const double now = NowUnix();
  for (const ValidationRow& r : v.rows) {
    ins.Reset();
    ins.Bind(1, v.key).Bind(2, r.scenario).Bind(3, ValidationKindName(r.kind)).Bind(4, r.dt_s);
    ins.Bind(5, ValidationStatusName(r.ok)).BindTextOrNull(6, r.error);
    // A failed MuJoCo replay has no outcome; a failed jumpsweep re-simulation
    // keeps its partial outcome but is judged infeasible (MODEL.md §7).
    const bool has_outcome = r.ok || r.kind != ValidationKind::kMujoco;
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
    BindReplay(ins, 17, r);
    ins.Run();
  }
  tx.Commit();
}

std::vector<ValidationRow> Validations::Read(const std::string& key,
                                             double* source_performance_m) const {
  const Database& db = store_.db();
  const Table t = Select(db,
      std::string("SELECT scenario, kind, dt_s, status, error, performance_m, jump_height_m, "
                  "takeoff_time_s, feasible, violations_json, details_json, source_performance_m, ") +
          kReplayColumns + " FROM validation WHERE run_key = ? ORDER BY rowid",
      {Value(key)});
  std::vector<ValidationRow> rows;
  for (const auto& c : t.rows) {
    ValidationRow r;
    r.scenario = ValueToString(c[0]);
    const std::optional<ValidationKind> kind = ParseValidationKind(ValueToString(c[1]));
    if (!kind) throw DbError("the database holds an unknown validation kind '" + ValueToString(c[1]) + "'");
    r.kind = *kind;
    r.dt_s = ValueToDouble(c[2]).value_or(0);
    r.ok = IsValidationOk(ValueToString(c[3]));
    r.error = ValueToString(c[4]);
    r.performance_m = ValueToDouble(c[5]).value_or(std::nan(""));
    r.jump_height_m = ValueToDouble(c[6]).value_or(std::nan(""));
    r.takeoff_time_s = ValueToDouble(c[7]).value_or(-1);
    if (const auto f = ValueToDouble(c[8])) r.feasible = *f != 0;
    const json viol = json::parse(ValueToString(c[9]), nullptr, false);
    if (viol.is_array()) r.violations = viol.get<std::vector<std::string>>();
    const json det = json::parse(ValueToString(c[10]), nullptr, false);
    if (det.is_object()) r.details = det;
    if (source_performance_m) *source_performance_m = ValueToDouble(c[11]).value_or(std::nan(""));
    if (r.kind == ValidationKind::kMujoco && ValueToDouble(c[13])) {  // written with schema 10's columns
      ReplayColumns rc;
      size_t i = 12;
      const auto num = [&] { return ValueToDouble(c[i++]).value_or(NAN); };
      if (const auto lim = ValueToDouble(c[i++])) rc.servo_torque_limit_Nm = *lim;
      rc.comparison_performance_m = num();
      rc.performance_gap = num();
      for (double& x : rc.at_limit_s) x = num();
      for (double& x : rc.tracking_error_deg) x = num();
      for (double& x : rc.peak_normal_N) x = num();
      for (double& x : rc.peak_tangential_N) x = num();
      for (double& x : rc.slip_mm) x = num();
      rc.final_trunk_angle_deg = num();
      for (int* x : {&rc.flights, &rc.jumps, &rc.unweightings, &rc.touchdowns}) {
        *x = static_cast<int>(ValueToDouble(c[i++]).value_or(0));
      }
      rc.timestep_s = num();
      rc.step_change_m = num();
      if (const auto p = ValueToDouble(c[i++])) rc.performed = *p != 0;
      rc.verdict = ValueToString(c[i++]);
      r.replay = rc;
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace jumpsweep::store
