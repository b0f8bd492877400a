// Store: writing finished runs (one transaction each, or per batch) and
// reading their time series back.
#include <nlohmann/json.hpp>

#include "engine/sim/timeseries.h"
#include "engine/store/store.h"

namespace jumpsweep::store {

namespace {

std::string Placeholders(size_t n) {
  std::string s;
  for (size_t i = 0; i < n; ++i) s += i ? ", ?" : "?";
  return s;
}

std::string ColumnList(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) s += (i ? ", \"" : "\"") + names[i] + "\"";
  return s;
}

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

// The prepared statements of a write, reused across the runs of a batch.
class ResultWriter {
 public:
  explicit ResultWriter(Database& db)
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

  void Write(const std::string& key, const RunResult& r, const std::string& engine_version,
             const std::string& git_commit, const std::string& shard, double now) {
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

  // Cross-seeding: `r` replaces the run's result (status ok, results row and
  // samples); its starts are appended after the existing ones, with
  // r.best_start relative to the first appended row.
  void WriteImprovement(const std::string& key, RunResult r) {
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

 private:
  void WriteSamples(const std::string& key, const RunResult& r) {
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

  // `origin`: the winning row's origin (default: looked up in r.starts).
  void WriteScalars(const std::string& key, const RunResult& r, std::string origin = "") {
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

  void WriteStart(const std::string& key, const StartResult& s) {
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

  Database& db_;
  Statement update_run_, delete_results_, delete_starts_, delete_samples_;
  Statement insert_result_, insert_start_, insert_sample_;
};

}  // namespace

void Store::WriteResult(const std::string& key, const RunResult& r,
                        const std::string& engine_version, const std::string& git_commit,
                        const std::string& shard) {
  Transaction tx(db_);
  ResultWriter(db_).Write(key, r, engine_version, git_commit, shard, Now());
  tx.Commit();
}

void Store::WriteResults(const std::vector<FinishedRun>& batch) {
  if (batch.empty()) return;
  Transaction tx(db_);
  ResultWriter writer(db_);
  const double now = Now();
  for (const FinishedRun& f : batch) {
    writer.Write(f.key, f.result, f.engine_version, f.git_commit, f.shard, now);
  }
  tx.Commit();
}

void Store::WriteCrossSeed(const CrossSeedRecord& c) {
  Transaction tx(db_);
  const double now = Now();
  if (c.improved) ResultWriter(db_).WriteImprovement(c.run_key, c.result);
  Statement st(db_,
               "INSERT OR REPLACE INTO cross_seed (sweep_name, run_key, pass, before_performance_m, "
               "before_free_points_json, after_performance_m, after_free_points_json, improved, "
               "donor_key, replays, feasible_replays, polished, wall_time_s, finished_at, "
               "before_design_json, after_design_json) "
               "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  st.Bind(1, c.sweep).Bind(2, c.run_key).Bind(3, c.pass);
  auto perf = [&](int i, const std::optional<double>& v) {
    if (v) st.Bind(i, *v); else st.BindNull(i);
  };
  perf(4, c.before.performance);
  st.Bind(5, nlohmann::json(c.before.free_points).dump());
  perf(6, c.after.performance);
  st.Bind(7, nlohmann::json(c.after.free_points).dump());
  st.Bind(8, c.improved ? 1 : 0).BindTextOrNull(9, c.donor_key);
  st.Bind(10, c.replays).Bind(11, c.feasible_replays).Bind(12, c.polished);
  st.Bind(13, c.wall_time_s).Bind(14, now);
  st.BindTextOrNull(15, c.before.design.empty() ? "" : DesignJson(c.before.design).dump());
  st.BindTextOrNull(16, c.after.design.empty() ? "" : DesignJson(c.after.design).dump()).Run();
  tx.Commit();
}

void Store::WriteCrossSeedPass(const std::string& sweep, int pass, int improved_runs,
                               double max_gain_m) {
  Transaction tx(db_);
  Statement st(db_,
               "INSERT OR REPLACE INTO cross_seed_passes (sweep_name, pass, improved_runs, "
               "max_gain_m, finished_at) VALUES (?, ?, ?, ?, ?)");
  st.Bind(1, sweep).Bind(2, pass).Bind(3, improved_runs).Bind(4, max_gain_m).Bind(5, Now()).Run();
  tx.Commit();
}

std::vector<std::vector<double>> Store::Samples(const std::string& key) const {
  const auto& cols = TimeSeriesColumns();
  Statement st(db_, "SELECT " + ColumnList(cols) + " FROM samples WHERE run_key = ? ORDER BY k");
  st.Bind(1, key);
  std::vector<std::vector<double>> rows;
  while (st.Step()) {
    std::vector<double> row(cols.size());
    for (size_t c = 0; c < cols.size(); ++c) row[c] = st.ColumnDouble(static_cast<int>(c));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace jumpsweep::store
