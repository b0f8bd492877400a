// ReportReads: the report's reads, each a table of named columns
// (report_reads.h).
#include "engine/store/report_reads.h"

#include <algorithm>
#include <stdexcept>

#include "engine/result/validation_rows.h"
#include "engine/sim/timeseries.h"
#include "engine/store/stored_input.h"
#include "engine/store/stored_run.h"

namespace jumpsweep::store {

Table ReportReads::UnsuccessfulRuns() const {
  return Select(
      store_.db(),
      "SELECT key, status, error FROM runs WHERE status IN ('failed', 'infeasible') ORDER BY key");
}

Table ReportReads::RunCountsByVersion() const {
  return Select(store_.db(),
                "SELECT coalesce(engine_version, ''), coalesce(git_commit, ''), count(*) FROM runs "
                "WHERE finished_at IS NOT NULL GROUP BY 1, 2 ORDER BY 1, 2");
}

std::vector<std::string> ReportReads::RunKeys() const { return AllRunKeys(store_.db()); }

Table ReportReads::SampleColumns(const std::string& key,
                                 const std::vector<std::string>& columns) const {
  const std::vector<std::string>& known = TimeSeriesColumns();
  std::string list;
  for (const std::string& c : columns) {
    if (std::find(known.begin(), known.end(), c) == known.end()) {
      throw std::invalid_argument("no time-series column '" + c + "'");
    }
    list += (list.empty() ? "" : ", ") + c;
  }
  return Select(store_.db(), "SELECT " + list + " FROM samples WHERE run_key = ? ORDER BY k",
                {key});
}

int64_t ReportReads::ValidationRowCount(const std::string& key) const {
  const Table n = Select(store_.db(), "SELECT count(*) FROM validation WHERE run_key = ?", {key});
  return n.rows.empty() ? 0 : static_cast<int64_t>(ValueToDouble(n.rows[0][0]).value_or(0));
}

Table ReportReads::LimitedReplayVerdict(const std::string& key) const {
  return Select(store_.db(),
                "SELECT performed, verdict FROM validation WHERE run_key = ? AND scenario = ?",
                {key, std::string(kMujocoLimited)});
}

Table ReportReads::RunRecord(const std::string& key) const {
  return Select(
      store_.db(),
      "SELECT key, status, error, attempts, host, shard, wall_time_s, engine_version, git_commit, "
      "datetime(finished_at, 'unixepoch') AS finished_utc, spec_json FROM runs WHERE key = ?",
      {key});
}

Table ReportReads::ResultRecord(const std::string& key) const {
  return Select(store_.db(), "SELECT * FROM results WHERE run_key = ?", {key});
}

Table ReportReads::SweepMemberships(const std::string& key) const {
  return Select(
      store_.db(),
      "SELECT sweep_name AS sweep, position FROM sweep_runs WHERE run_key = ? ORDER BY sweep_name",
      {key});
}

std::string RunRowsSql(const std::string& table, const std::string& key) {
  if (table != "results" && table != "starts" && table != "validation") {
    throw std::invalid_argument("RunRowsSql: no table '" + table + "'");
  }
  // The key's first 12 digits, as the report names its pages (a run key is
  // 64 hex digits, so the pattern holds no quote or wildcard).
  return "SELECT * FROM " + table + " WHERE run_key LIKE '" + CheckedRunKey(key).substr(0, 12) +
         "%'" + (table == "starts" ? " ORDER BY idx" : "");
}

Table ReportReads::StartRecords(const std::string& key) const {
  return Select(
      store_.db(),
      "SELECT idx, origin, guess, status, feasible, performance_m, violation, evaluations, "
      "iterations, "
      "termination, donor_key, pass, wall_time_s, error FROM starts WHERE run_key = ? ORDER BY idx",
      {key});
}

Table ReportReads::ValidationSummary(const std::string& key) const {
  return Select(
      store_.db(),
      "SELECT scenario, kind, dt_s, status, performance_m, jump_height_m, takeoff_time_s, "
      "feasible, error FROM validation WHERE run_key = ? ORDER BY kind, scenario",
      {key});
}

Table ReportReads::ReplayRecords(const std::string& key) const {
  return Select(
      store_.db(),
      "SELECT scenario, servo_torque_limit_Nm, performance_m, comparison_performance_m, "
      "performance_gap, tracking_error_hip_deg, tracking_error_knee_deg, "
      "tracking_error_ankle_deg, at_limit_hip_s, at_limit_knee_s, at_limit_ankle_s, "
      "peak_normal_heel_N, peak_normal_toe_N, peak_tangential_heel_N, peak_tangential_toe_N, "
      "slip_heel_mm, slip_toe_mm, final_trunk_angle_deg, flights, jumps, unweightings, "
      "touchdowns, mujoco_timestep_s, step_change_m, performed, verdict FROM validation "
      "WHERE run_key = ? AND kind = 'mujoco' ORDER BY scenario DESC",
      {key});
}

Table ReportReads::SweepCells() const {
  return Select(
      store_.db(),
      "SELECT w.sweep_name, coalesce(s.title, ''), r.key, r.status, r.spec_json, p.performance_m "
      "FROM sweep_runs AS w JOIN runs AS r ON r.key = w.run_key "
      "LEFT JOIN sweeps AS s ON s.name = w.sweep_name "
      "LEFT JOIN results AS p ON p.run_key = r.key ORDER BY w.sweep_name, w.position");
}

Table ReportReads::RunsWithResults() const {
  return Select(
      store_.db(),
      "SELECT r.key, r.status, r.spec_json, r.engine_version, r.wall_time_s, r.finished_at, "
      "s.jump_height_m, s.jump_distance_m, s.jumps, s.unweightings, s.min_clearance_m, "
      "s.min_clearance_point, s.peak_spring_tension_N, s.best_origin, v.performed, v.verdict, "
      "v.source_performance_m, s.performance_m "
      "FROM runs AS r LEFT JOIN results AS s ON s.run_key = r.key "
      "LEFT JOIN validation AS v ON v.run_key = r.key AND v.scenario = ? "
      "ORDER BY r.key",
      {std::string(kMujocoLimited)});
}

Table ReportReads::ValidationRecords(const std::string& key) const {
  return Select(store_.db(), "SELECT * FROM validation WHERE run_key = ? ORDER BY rowid", {key});
}

}  // namespace jumpsweep::store
