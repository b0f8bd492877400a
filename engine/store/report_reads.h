// The report's reads (engine/report/): each a table of named columns (or
// keys), the SQL here so that the report never names the schema. Units are
// the columns' own (schema/*.sql).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/store/store.h"

namespace jumpsweep::store {

class ReportReads {
 public:
  explicit ReportReads(const Store& store) : store_(store) {}

  // ---- over every run ----
  Table UnsuccessfulRuns() const;    // key, status, error of the failed and infeasible runs, by key
  Table RunCountsByVersion() const;  // engine_version, git_commit, finished runs
  std::vector<std::string> RunKeys() const;  // every run key, sorted
  // Every sweep's runs in sweep order: sweep, title, key, status, spec_json, performance_m.
  Table SweepCells() const;
  // Every run by key with its result's and its torque-limited replay's columns.
  Table RunsWithResults() const;

  // ---- of one run ----
  // Its samples by k, these TimeSeriesColumns() only (std::invalid_argument
  // for another name).
  Table SampleColumns(const std::string& key, const std::vector<std::string>& columns) const;
  Table RunRecord(const std::string& key) const;         // the runs row, finished_utc, spec_json last
  Table ResultRecord(const std::string& key) const;      // the results row, every column
  Table SweepMemberships(const std::string& key) const;  // sweep, position, by sweep
  Table StartRecords(const std::string& key) const;      // the starts rows, by idx
  int64_t ValidationRowCount(const std::string& key) const;
  Table LimitedReplayVerdict(const std::string& key) const;  // performed, verdict
  Table ValidationSummary(const std::string& key) const;  // scenario, kind, dt_s, status, ...
  Table ReplayRecords(const std::string& key) const;      // the MuJoCo rows' replay columns
  Table ValidationRecords(const std::string& key) const;  // the validation rows, every column

 private:
  const Store& store_;
};

// The read-only SELECT of every column of run `key`'s rows of `table`
// ("results", "starts" by idx, "validation"), for `jumpsweep sql`: where the
// HTML report points for what it shows cut. `key` is checked (CheckedRunKey);
// another table is std::invalid_argument.
std::string RunRowsSql(const std::string& table, const std::string& key);

}  // namespace jumpsweep::store
