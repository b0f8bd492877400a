// The prepared statements that write a run's result (its runs row, results
// row, starts and samples), reused across the runs of a batch. The store's
// own: Results writes finished runs with it, CrossSeedLog improvements.
// The caller holds the transaction.
#pragma once

#include <string>

#include "engine/result/run_result.h"
#include "engine/store/sqlite.h"

namespace jumpsweep::store {

class ResultWriter {
 public:
  explicit ResultWriter(Database& db);

  // The finished run `key`: the runs row (status, error, finished_at = now
  // (Unix s), wall time, versions, shard; lease cleared), the results row
  // (ok/infeasible only), starts and samples, replacing earlier rows for
  // the key. Throws DbError for an unknown key, a bad status or a sample
  // row of the wrong width.
  void Write(const std::string& key, const RunResult& r, const std::string& engine_version,
             const std::string& git_commit, const std::string& shard, double now);
  // Cross-seeding: `r` replaces the run's result (status ok, results row and
  // samples); its starts are appended after the existing ones, with
  // r.best_start relative to the first appended row.
  void WriteImprovement(const std::string& key, RunResult r);

 private:
  void WriteSamples(const std::string& key, const RunResult& r);
  // `origin`: the winning row's origin ("": looked up in r.starts).
  void WriteScalars(const std::string& key, const RunResult& r, std::string origin = "");
  void WriteStart(const std::string& key, const StartResult& s);

  Database& db_;
  Statement update_run_, delete_results_, delete_starts_, delete_samples_;
  Statement insert_result_, insert_start_, insert_sample_;
};

}  // namespace jumpsweep::store
