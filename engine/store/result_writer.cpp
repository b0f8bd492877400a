// ResultWriter: the statements that write a run's result (result_writer.h).
#include "engine/store/result_writer.h"

#include <nlohmann/json.hpp>

#include "engine/sim/timeseries.h"

namespace jumpsweep::store {

namespace {

std::vector<std::string> ResultColumnNames() {
  std::vector<std::string> names;
  for (const auto& [name, value] : ResultScalars(RunResult{})) names.push_back(name);
  names.push_back("free_points_json");
  names.push_back("violations_json");
  names.push_back("min_clearance_point");
  names.push_back("flights_json");
  names.push_back("best_origin");
  names.push_back("design_json");
  names.push_back("worst_scenario");
  names.push_back("touchdowns_json");
  names.push_back("ladder_json");
  return names;
}

}  // namespace

ResultWriter::ResultWriter(Database& db)
    : db_(db),
      update_run_(db,
                  "UPDATE runs SET status = ?, error = ?, finished_at = ?, wall_time_s = ?, "
                  "engine_version = ?, git_commit = ?, shard = ?, lease_expires_at = NULL "
                  "WHERE key = ?"),
      delete_results_(db, "DELETE FROM results WHERE run_key = ?"),
      delete_starts_(db, "DELETE FROM starts WHERE run_key = ?"),
      delete_samples_(db, "DELETE FROM samples WHERE run_key = ?"),
      insert_result_(db, "INSERT INTO results (run_key, " + ColumnList(ResultColumnNames()) +
                             ") VALUES (" + Placeholders(ResultColumnNames().size() + 1) + ")"),
      insert_start_(db,
                    "INSERT INTO starts (run_key, idx, guess, status, error, initial_cost, "
                    "final_cost, performance_m, jump_height_m, jump_distance_m, feasible, "
                    "iterations, termination, message, wall_time_s, lcp_fallbacks, "
                    "free_points_json, origin, evaluations, donor_key, pass, violation, design_json) "
                    "VALUES (" + Placeholders(23) + ")"),
      insert_sample_(db, "INSERT INTO samples (run_key, k, " + ColumnList(TimeSeriesColumns()) +
                             ") VALUES (" + Placeholders(TimeSeriesColumns().size() + 2) + ")") {}

void ResultWriter::Write(const std::string& key, const RunResult& r,
                         const std::string& engine_version, const std::string& git_commit,
                         const std::string& shard, double now) {
  if (!IsFinished(r.status)) {
    throw DbError("run " + key + ": cannot store a result with status '" +
                  StatusName(r.status) + "'");
  }
  update_run_.Reset();
  update_run_.Bind(1, StatusName(r.status)).BindTextOrNull(2, r.error).Bind(3, now).Bind(4, r.wall_time_s);
  update_run_.BindTextOrNull(5, engine_version).BindTextOrNull(6, git_commit);
  update_run_.BindTextOrNull(7, shard).Bind(8, key).Run();
  if (db_.Changes() == 0) throw DbError("run " + key + " is not in the database " + db_.path());
  for (Statement* del : {&delete_results_, &delete_starts_, &delete_samples_}) {
    del->Reset();
    del->Bind(1, key).Run();
  }
  if (r.status != RunStatus::kFailed) WriteScalars(key, r);
  for (const StartResult& s : r.starts) WriteStart(key, s);
  WriteSamples(key, r);
}

void ResultWriter::WriteImprovement(const std::string& key, RunResult r) {
  Statement base(db_, "SELECT COALESCE(MAX(idx) + 1, 0) FROM starts WHERE run_key = ?");
  base.Bind(1, key);
  base.Step();
  const int first = static_cast<int>(base.ColumnInt64(0));
  const std::string origin = OriginName(r.starts.at(r.best_start).origin);
  for (StartResult& s : r.starts) s.index += first;
  r.best_start += first;
  Statement run(db_, "UPDATE runs SET status = 'ok', error = NULL WHERE key = ?");
  run.Bind(1, key).Run();
  if (db_.Changes() == 0) throw DbError("run " + key + " is not in the database " + db_.path());
  for (Statement* del : {&delete_results_, &delete_samples_}) {
    del->Reset();
    del->Bind(1, key).Run();
  }
  WriteScalars(key, r, origin);
  for (const StartResult& s : r.starts) WriteStart(key, s);
  WriteSamples(key, r);
}

void ResultWriter::WriteSamples(const std::string& key, const RunResult& r) {
  const size_t width = TimeSeriesColumns().size();
  for (size_t k = 0; k < r.samples.size(); ++k) {
    const std::vector<double>& row = r.samples[k];
    if (row.size() != width) {
      throw DbError("run " + key + ": sample row " + std::to_string(k) + " has " +
                    std::to_string(row.size()) + " values, expected " + std::to_string(width));
    }
    insert_sample_.Reset();
    insert_sample_.Bind(1, key).Bind(2, static_cast<int64_t>(k));
    for (size_t c = 0; c < width; ++c) insert_sample_.Bind(static_cast<int>(c) + 3, row[c]);
    insert_sample_.Run();
  }
}

void ResultWriter::WriteScalars(const std::string& key, const RunResult& r, std::string origin) {
  insert_result_.Reset();
  int i = 1;
  insert_result_.Bind(i++, key);
  for (const auto& [name, value] : ResultScalars(r)) insert_result_.Bind(i++, value);
  insert_result_.Bind(i++, nlohmann::json(r.free_points).dump());
  insert_result_.Bind(i++, nlohmann::json(r.summary.feasibility.violations).dump());
  insert_result_.Bind(i++, r.summary.min_clearance_point);
  insert_result_.Bind(i++, FlightsJson(r.summary).dump());
  if (origin.empty() && r.best_start >= 0 && r.best_start < static_cast<int>(r.starts.size())) {
    origin = OriginName(r.starts[r.best_start].origin);
  }
  insert_result_.BindTextOrNull(i++, origin);
  insert_result_.BindTextOrNull(i++, r.design.empty() ? "" : DesignJson(r.design).dump());
  insert_result_.BindTextOrNull(i++, r.worst_scenario);
  insert_result_.Bind(i++, TouchdownsJson(r.summary).dump());
  insert_result_.Bind(i++, LadderJson(r.ladder).dump());
  insert_result_.Run();
}

void ResultWriter::WriteStart(const std::string& key, const StartResult& s) {
  Statement& st = insert_start_;
  st.Reset();
  st.Bind(1, key).Bind(2, s.index).Bind(3, s.guess).Bind(4, StatusName(s.status)).BindTextOrNull(5, s.error);
  st.Bind(6, s.initial_cost).Bind(7, s.final_cost).Bind(8, s.performance);
  st.Bind(9, s.jump_height_m).Bind(10, s.jump_distance_m).Bind(11, s.feasible ? 1 : 0);
  st.Bind(12, s.iterations).Bind(13, s.termination).Bind(14, s.message);
  st.Bind(15, s.wall_time_s).Bind(16, s.lcp_fallbacks);
  st.Bind(17, nlohmann::json(s.free_points).dump()).Bind(18, OriginName(s.origin)).Bind(19, s.evaluations);
  st.BindTextOrNull(20, s.donor_key).Bind(21, s.pass).Bind(22, s.violation);
  st.BindTextOrNull(23, s.design.empty() ? "" : DesignJson(s.design).dump()).Run();
}

}  // namespace jumpsweep::store
