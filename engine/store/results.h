// Finished runs' results: written with their starts and samples (one
// transaction per run, or per batch), and read back as time series and as
// the stored winners a new run may start from.
#pragma once

#include <string>
#include <vector>

#include "engine/result/run_result.h"
#include "engine/store/store.h"

namespace jumpsweep::store {

// One finished run for WriteBatch.
struct FinishedRun {
  std::string key;
  RunResult result;
  std::string engine_version, git_commit, shard;  // shard "I/N", or "" (NULL)
};

// An ok run's winner as stored (OkWinners).
struct StoredWinner {
  std::string key;
  std::string spec_json;            // the run's canonical keys
  double performance = 0;           // its value, m
  std::vector<double> free_points;  // its winning control points, rad
};

class Results {
 public:
  explicit Results(Store& store) : store_(store) {}

  // One transaction: the runs row (status, error, finished_at = now, wall
  // time, versions, shard; lease cleared), the results row (ok/infeasible
  // only), starts and samples, replacing earlier rows for the key
  // (idempotent). Every sample row must have TimeSeriesColumns().size()
  // values. Throws DbError (nothing written) for an unknown key, a bad
  // status or width.
  void Write(const std::string& key, const RunResult& r, const std::string& engine_version,
             const std::string& git_commit, const std::string& shard);
  // Several finished runs in one transaction (all or nothing).
  void WriteBatch(const std::vector<FinishedRun>& batch);

  // The run's samples by k, in TimeSeriesColumns() order (their units);
  // NULL -> NaN.
  std::vector<std::vector<double>> Samples(const std::string& key) const;
  // Every ok run's winner with its canonical spec JSON, by key: the stored
  // motions a new run may start from (engine/crossseed/stored_starts.h).
  std::vector<StoredWinner> OkWinners() const;

 private:
  Store& store_;
};

}  // namespace jumpsweep::store
