// CrossSeedLog: cross-seeding's rows, passes and claims (cross_seed_log.h).
#include "engine/store/cross_seed_log.h"

#include <nlohmann/json.hpp>

#include "engine/store/process.h"
#include "engine/store/result_writer.h"
#include "engine/store/stored_input.h"

namespace jumpsweep::store {

namespace {

std::vector<std::pair<std::string, double>> DesignOf(const std::string& text) {
  std::vector<std::pair<std::string, double>> d;
  if (text.empty()) return d;
  const nlohmann::json j = ParseStoredJson(text, "a cross-seeding winner's design_json");
  if (!j.is_object()) throw DbError("a cross-seeding winner's design_json is not an object");
  for (const auto& [name, value] : j.items()) {  // items() must not outlive j
    if (!value.is_number()) throw DbError("a cross-seeding winner's design_json holds a non-number");
    d.emplace_back(name, value.get<double>());
  }
  return d;
}

std::optional<double> PerformanceOf(const Statement& st, int col) {
  if (st.IsNull(col)) return std::nullopt;
  return st.ColumnDouble(col);
}

}  // namespace

std::vector<Winner> CrossSeedLog::FrozenWinners(const std::string& sweep, int pass) const {
  const Database& db = store_.db();
  // A run's winner as of the end of pass p: its row p's `after`; a run
  // without a row of pass p (pass 0, or a run added to the sweep after its
  // passes p and before) is as its next row found it, that row's `before`;
  // a run with no later row either is its current result.
  const std::string sql =
      "SELECT r.key, r.status, "
      "  CASE WHEN c.run_key IS NOT NULL THEN c.after_performance_m "
      "       WHEN n.run_key IS NOT NULL THEN n.before_performance_m "
      "       WHEN r.status = 'ok' THEN s.performance_m END, "
      "  CASE WHEN c.run_key IS NOT NULL THEN c.after_free_points_json "
      "       WHEN n.run_key IS NOT NULL THEN n.before_free_points_json ELSE s.free_points_json END, "
      "  CASE WHEN c.run_key IS NOT NULL THEN c.after_design_json "
      "       WHEN n.run_key IS NOT NULL THEN n.before_design_json ELSE s.design_json END "
      "FROM sweep_runs AS m JOIN runs AS r ON r.key = m.run_key "
      "LEFT JOIN results AS s ON s.run_key = r.key "
      "LEFT JOIN cross_seed AS c ON c.sweep_name = m.sweep_name AND c.run_key = r.key AND c.pass = ?1 "
      "LEFT JOIN cross_seed AS n ON n.sweep_name = m.sweep_name AND n.run_key = r.key AND n.pass = "
      "  (SELECT min(x.pass) FROM cross_seed AS x "
      "   WHERE x.sweep_name = m.sweep_name AND x.run_key = r.key AND x.pass > ?1) "
      "WHERE m.sweep_name = ?2 ORDER BY m.position";
  Statement st(db, sql);
  st.Bind(1, pass).Bind(2, sweep);
  std::vector<Winner> out;
  while (st.Step()) {
    Winner w;
    w.key = st.ColumnText(0);
    w.status = StatusOf(st.ColumnText(1));
    w.performance = PerformanceOf(st, 2);
    w.free_points = WinnerPoints(st.ColumnText(3));
    w.design = DesignOf(st.IsNull(4) ? "" : st.ColumnText(4));
    out.push_back(std::move(w));
  }
  return out;
}

std::vector<std::string> CrossSeedLog::Done(const std::string& sweep, int pass) const {
  const Database& db = store_.db();
  Statement st(db, "SELECT run_key FROM cross_seed WHERE sweep_name = ? AND pass = ? ORDER BY run_key");
  st.Bind(1, sweep).Bind(2, pass);
  std::vector<std::string> keys;
  while (st.Step()) keys.push_back(st.ColumnText(0));
  return keys;
}

std::pair<int, double> CrossSeedLog::LastPass(const std::string& sweep) const {
  const Database& db = store_.db();
  Statement st(db,
               "SELECT pass, max_gain_m FROM cross_seed_passes WHERE sweep_name = ? "
               "ORDER BY pass DESC LIMIT 1");
  st.Bind(1, sweep);
  if (!st.Step()) return {0, 0.0};
  return {static_cast<int>(st.ColumnInt64(0)), st.ColumnDouble(1)};
}

void CrossSeedLog::Write(const CrossSeedRecord& c) {
  Database& db = store_.db();
  Transaction tx(db);
  const double now = store_.Now();
  if (c.improved) ResultWriter(db).WriteImprovement(c.run_key, c.result);
  Statement st(db,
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

void CrossSeedLog::WritePass(const std::string& sweep, int pass, int improved_runs,
                             double max_gain_m) {
  Database& db = store_.db();
  Transaction tx(db);
  Statement st(db,
               "INSERT OR REPLACE INTO cross_seed_passes (sweep_name, pass, improved_runs, "
               "max_gain_m, finished_at) VALUES (?, ?, ?, ?, ?)");
  st.Bind(1, sweep).Bind(2, pass).Bind(3, improved_runs).Bind(4, max_gain_m).Bind(5, store_.Now()).Run();
  tx.Commit();
}

bool CrossSeedLog::Claim(const std::string& sweep, const std::string& host, int64_t pid,
                         double lease_s) {
  Database& db = store_.db();
  const std::string identity = ProcessIdentity(pid);
  Transaction tx(db);
  const double now = store_.Now();
  Statement sel(db,
                "SELECT host, pid, lease_expires_at, pid_start FROM cross_seed_claims "
                "WHERE sweep_name = ?");
  sel.Bind(1, sweep);
  if (sel.Step()) {
    const bool mine = sel.ColumnText(0) == host && sel.ColumnInt64(1) == pid;
    const bool live = sel.ColumnDouble(2) > now &&
                      !HolderGone(host, sel.ColumnText(0), sel.ColumnInt64(1), sel.ColumnText(3));
    if (!mine && live) return false;  // held by a live claim
  }
  Statement up(db,
               "INSERT OR REPLACE INTO cross_seed_claims "
               "(sweep_name, host, pid, pid_start, lease_expires_at) VALUES (?, ?, ?, ?, ?)");
  up.Bind(1, sweep)
      .Bind(2, host)
      .Bind(3, pid)
      .BindTextOrNull(4, identity)
      .Bind(5, now + lease_s)
      .Run();
  tx.Commit();
  return true;
}

void CrossSeedLog::Release(const std::string& sweep, const std::string& host, int64_t pid) {
  Database& db = store_.db();
  Transaction tx(db);
  Statement del(db, "DELETE FROM cross_seed_claims WHERE sweep_name = ? AND host = ? AND pid = ?");
  del.Bind(1, sweep).Bind(2, host).Bind(3, pid).Run();
  tx.Commit();
}

}  // namespace jumpsweep::store
