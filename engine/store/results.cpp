// Results: writing finished runs and reading back their samples and the
// stored winners (results.h).
#include "engine/store/results.h"

#include "engine/sim/timeseries.h"
#include "engine/store/result_writer.h"
#include "engine/store/stored_input.h"

namespace jumpsweep::store {

void Results::Write(const std::string& key, const RunResult& r, const std::string& engine_version,
                    const std::string& git_commit, const std::string& shard) {
  Database& db = store_.db();
  Transaction tx(db);
  ResultWriter(db).Write(key, r, engine_version, git_commit, shard, store_.Now());
  tx.Commit();
}

void Results::WriteBatch(const std::vector<FinishedRun>& batch) {
  if (batch.empty()) return;
  Database& db = store_.db();
  Transaction tx(db);
  ResultWriter writer(db);
  const double now = store_.Now();
  for (const FinishedRun& f : batch) {
    writer.Write(f.key, f.result, f.engine_version, f.git_commit, f.shard, now);
  }
  tx.Commit();
}

std::vector<std::vector<double>> Results::Samples(const std::string& key) const {
  const Database& db = store_.db();
  const auto& cols = TimeSeriesColumns();
  Statement st(db, "SELECT " + ColumnList(cols) + " FROM samples WHERE run_key = ? ORDER BY k");
  st.Bind(1, key);
  std::vector<std::vector<double>> rows;
  while (st.Step()) {
    std::vector<double> row(cols.size());
    for (size_t c = 0; c < cols.size(); ++c) row[c] = st.ColumnDouble(static_cast<int>(c));
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<StoredWinner> Results::OkWinners() const {
  const Database& db = store_.db();
  Statement st(db,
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
    w.free_points = WinnerPoints(st.ColumnText(3));
    out.push_back(std::move(w));
  }
  return out;
}

}  // namespace jumpsweep::store
