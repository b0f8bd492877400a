// Store: reading the frozen winners and progress of cross-seeding, and the
// stored winners a new run may start from.
#include <nlohmann/json.hpp>

#include "engine/store/process.h"
#include "engine/store/store.h"
#include "engine/store/stored_input.h"

namespace jumpsweep::store {
namespace {

std::vector<double> PointsOf(const std::string& text) {
  if (text.empty()) return {};
  const nlohmann::json j = ParseStoredJson(text, "a cross-seeding winner's free_points_json");
  try {
    return j.get<std::vector<double>>();
  } catch (const nlohmann::json::exception&) {
    throw DbError("a cross-seeding winner's free_points_json in the database is not an array "
                  "of numbers");
  }
}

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

std::vector<Winner> Store::FrozenWinners(const std::string& sweep, int pass) const {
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
  Statement st(db_, sql);
  st.Bind(1, pass).Bind(2, sweep);
  std::vector<Winner> out;
  while (st.Step()) {
    Winner w;
    w.key = st.ColumnText(0);
    w.status = StatusOf(st.ColumnText(1));
    w.performance = PerformanceOf(st, 2);
    w.free_points = PointsOf(st.ColumnText(3));
    w.design = DesignOf(st.IsNull(4) ? "" : st.ColumnText(4));
    out.push_back(std::move(w));
  }
  return out;
}

std::vector<StoredWinner> Store::OkWinners() const {
  Statement st(db_,
               "SELECT r.key, r.spec_json, s.performance_m, s.free_points_json "
               "FROM runs AS r JOIN results AS s ON s.run_key = r.key "
               "WHERE r.status = 'ok' AND s.performance_m IS NOT NULL "
               "AND s.free_points_json IS NOT NULL ORDER BY r.key");
  std::vector<StoredWinner> out;
  while (st.Step()) {
    StoredWinner w;
    w.key = st.ColumnText(0);
    w.spec_json = st.ColumnText(1);
    w.performance = st.ColumnDouble(2);
    w.free_points = PointsOf(st.ColumnText(3));
    out.push_back(std::move(w));
  }
  return out;
}

std::vector<std::string> Store::CrossSeedDone(const std::string& sweep, int pass) const {
  Statement st(db_, "SELECT run_key FROM cross_seed WHERE sweep_name = ? AND pass = ? ORDER BY run_key");
  st.Bind(1, sweep).Bind(2, pass);
  std::vector<std::string> keys;
  while (st.Step()) keys.push_back(st.ColumnText(0));
  return keys;
}

std::pair<int, double> Store::LastCrossSeedPass(const std::string& sweep) const {
  Statement st(db_,
               "SELECT pass, max_gain_m FROM cross_seed_passes WHERE sweep_name = ? "
               "ORDER BY pass DESC LIMIT 1");
  st.Bind(1, sweep);
  if (!st.Step()) return {0, 0.0};
  return {static_cast<int>(st.ColumnInt64(0)), st.ColumnDouble(1)};
}

bool Store::ClaimCrossSeed(const std::string& sweep, const std::string& host, int64_t pid,
                           double lease_s) {
  const std::string identity = ProcessIdentity(pid);
  Transaction tx(db_);
  const double now = Now();
  Statement sel(db_,
                "SELECT host, pid, lease_expires_at, pid_start FROM cross_seed_claims "
                "WHERE sweep_name = ?");
  sel.Bind(1, sweep);
  if (sel.Step()) {
    const bool mine = sel.ColumnText(0) == host && sel.ColumnInt64(1) == pid;
    const bool live = sel.ColumnDouble(2) > now &&
                      !HolderGone(host, sel.ColumnText(0), sel.ColumnInt64(1), sel.ColumnText(3));
    if (!mine && live) return false;  // held by a live claim
  }
  Statement up(db_,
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

void Store::ReleaseCrossSeed(const std::string& sweep, const std::string& host, int64_t pid) {
  Transaction tx(db_);
  Statement del(db_, "DELETE FROM cross_seed_claims WHERE sweep_name = ? AND host = ? AND pid = ?");
  del.Bind(1, sweep).Bind(2, host).Bind(3, pid).Run();
  tx.Commit();
}

}  // namespace jumpsweep::store
