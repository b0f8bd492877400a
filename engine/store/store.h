// The SQLite results store (docs/database.md): sweeps, runs with
// claim leases, results, per-start records and time series; status
// summaries, queries, read-only SQL and shard merging. The schema is
// schema/*.sql (documented there, column units in comments).
//
// One Store per thread: its methods are not thread-safe, the caller
// serializes. Several processes (or threads, each with its own Store) may
// share one database file on a local disk: writes take the write lock with
// BEGIN IMMEDIATE and wait for each other.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/result/run_result.h"
#include "engine/result/validation_rows.h"
#include "engine/store/sqlite.h"

namespace jumpsweep::store {

// (run key, canonical spec JSON text) pairs, in sweep order.
using RunList = std::vector<std::pair<std::string, std::string>>;

// A runs.status value read from a database; DbError when it names no status
// (the CHECK constraint of schema/001 makes that a damaged file).
RunStatus StatusOf(const std::string& text);

// One finished run for WriteResults.
struct FinishedRun {
  std::string key;
  RunResult result;
  std::string engine_version, git_commit, shard;  // shard "I/N", or "" (NULL)
};

// A run's winner at some point of cross-seeding.
struct Winner {
  std::string key;
  RunStatus status = RunStatus::kPending;
  std::optional<double> performance;  // its value; nullopt: no feasible motion
  std::vector<double> free_points;    // empty: none
  // Co-design: the design values the winner was judged with (empty: the
  // run has no design keys).
  std::vector<std::pair<std::string, double>> design;
};

// An ok run's winner as stored (OkWinners).
struct StoredWinner {
  std::string key;
  std::string spec_json;            // the run's canonical keys
  double performance = 0;           // its value, m
  std::vector<double> free_points;  // its winning control points, rad
};

// One run's outcome of one cross-seeding pass (a cross_seed row).
struct CrossSeedRecord {
  std::string sweep, run_key;
  int pass = 0;
  Winner before, after;
  bool improved = false;
  std::string donor_key;   // improved: whose winner gave it
  int replays = 0, feasible_replays = 0, polished = 0;
  double wall_time_s = 0;
  RunResult result;        // improved: the new result; starts are the rows to append
};

// `jumpsweep status` for one sweep (name "" = runs that are in no sweep).
struct SweepStatus {
  struct Failure {
    std::string key_prefix;  // first 12 hex digits of the run key
    std::string error;
  };
  struct Worker {             // runs ever claimed, grouped by (shard, host)
    std::string shard, host;  // "" when NULL
    int64_t finished = 0, running = 0;
    double wall_time_s = 0;  // of the finished ones, s
  };
  std::string name, title;
  int64_t total = 0;
  std::map<std::string, int64_t> counts;  // every status -> runs (zeros included)
  int64_t stale_running = 0;              // running with an expired lease (dead worker)
  int64_t dead_local_running = 0;         // running, held by a process of local_host that is gone
  std::vector<int64_t> dead_local_pids;   // those processes' pids
  double wall_time_s = 0;                 // sum over finished runs, s
  std::vector<Failure> failures;
  std::vector<Worker> workers;
};

// A run not finished (running or pending): who holds or last held it. For
// `run` to say why it ends with runs left.
struct Lease {
  std::string key, host;  // host "" when never claimed
  int64_t pid = 0;
  double expires_at = 0;     // unix s; NaN when none
  bool holder_gone = false;  // on local_host, and that process is gone
};

// True when a lease taken by (host, pid, identity) is held by a process of
// local_host (this machine) that is gone (see process.h). "" local_host:
// never.
bool HolderGone(const std::string& local_host, const std::string& host, int64_t pid,
                const std::string& identity);

class Store {
 public:
  // Opens (and, when writable, creates and migrates) the database at
  // `path`. Throws DbError: missing file (read-only), a schema version
  // newer than this binary, or (read-only) one older than it.
  static Store Open(const std::string& path, bool read_only = false);

  Store(Store&&) noexcept = default;
  Store& operator=(Store&&) noexcept = default;

  const std::string& path() const { return db_.path(); }
  Database& db() { return db_; }
  const Database& db() const { return db_; }

  // The clock every stored time and lease is read from (Unix seconds):
  // NowUnix unless a test sets another, to expire a lease or order two
  // writes without sleeping.
  using Clock = std::function<double()>;
  void SetClock(Clock clock) { clock_ = std::move(clock); }
  double Now() const { return clock_(); }

  // ---- sweeps and runs ----
  // One transaction: upserts the sweep (title, path), inserts the runs it
  // lacks as 'pending' (existing runs are never touched) and upserts
  // membership with position = index in `runs`.
  void RegisterSweep(const std::string& name, const std::string& title, const std::string& path,
                     const RunList& runs);
  // Inserts the runs it lacks as 'pending', in no sweep (e.g. `optimize --db`).
  void AddRuns(const RunList& runs);
  // key -> status for the keys that exist.
  std::map<std::string, RunStatus> Statuses(const std::vector<std::string>& keys) const;
  std::optional<RunStatus> Status(const std::string& key) const;
  std::optional<std::string> SpecJson(const std::string& key) const;
  // The full key for a unique prefix (>= 1 hex digit). Throws QueryError
  // when none or several runs match.
  std::string ResolveKey(const std::string& prefix) const;
  std::vector<std::string> SweepNames() const;
  // The sweep's run keys by position. Throws QueryError for an unknown sweep.
  std::vector<std::string> SweepKeys(const std::string& sweep) const;

  // ---- claiming (leases make kill -9 and several workers safe) ----
  // Atomically claims the first candidate that is 'pending', or 'running'
  // with an expired lease or held by a gone process of this host (its
  // worker died), or 'failed' if retry_failed: status 'running', host, pid
  // and its identity (process.h), lease_expires_at = now + lease_s,
  // attempts + 1, started_at = now. nullopt when none is claimable. `host`
  // must be this machine's name and `pid` a process on it: a lease of the
  // same host is judged by /proc.
  std::optional<std::string> ClaimRun(const std::vector<std::string>& candidates, bool retry_failed,
                                      const std::string& host, int64_t pid, double lease_s);
  // The same for up to n candidates in one transaction, in candidate order.
  std::vector<std::string> ClaimRuns(const std::vector<std::string>& candidates, int n,
                                     bool retry_failed, const std::string& host, int64_t pid,
                                     double lease_s);
  // Heartbeat: extends the leases still held by (host, pid) to now + lease_s.
  // Returns how many were renewed (fewer: a lease was lost to a reclaim).
  int RenewLeases(const std::vector<std::string>& keys, const std::string& host, int64_t pid,
                  double lease_s);
  // Returns running runs to 'pending' (Ctrl-C). Finished runs are untouched.
  void ReleaseRuns(const std::vector<std::string>& keys);
  // The keys' runs that are running or pending, with their (last) holders,
  // in the keys' order; holder_gone judged for local_host.
  std::vector<Lease> UnfinishedRuns(const std::vector<std::string>& keys,
                                    const std::string& local_host) const;

  // ---- results ----
  // One transaction: the runs row (status, error, finished_at, wall time,
  // versions, shard; lease cleared), the results row (ok/infeasible only),
  // starts and samples, replacing earlier rows for the key (idempotent).
  // Every sample row must have TimeSeriesColumns().size() values. Throws
  // DbError (nothing written) for an unknown key, a bad status or width.
  void WriteResult(const std::string& key, const RunResult& r, const std::string& engine_version,
                   const std::string& git_commit, const std::string& shard);
  // Several finished runs in one transaction (all or nothing).
  void WriteResults(const std::vector<FinishedRun>& batch);
  // ---- cross-seeding (engine/crossseed/) ----
  // The sweep's runs' winners as of the end of pass `pass` (0: before any
  // pass, i.e. each run's own search), in sweep order. A run without a row
  // of that pass (one added to the sweep later) is as its next pass found
  // it, or as its result is when it has no row yet.
  std::vector<Winner> FrozenWinners(const std::string& sweep, int pass) const;
  // Every ok run's winner with its canonical spec JSON, by key: the stored
  // motions a new run may start from (engine/crossseed/stored_starts.h).
  std::vector<StoredWinner> OkWinners() const;
  // Keys of the sweep's runs that have a cross_seed row for `pass`.
  std::vector<std::string> CrossSeedDone(const std::string& sweep, int pass) const;
  // The highest finished pass of the sweep (0: none), and its max gain.
  std::pair<int, double> LastCrossSeedPass(const std::string& sweep) const;
  // One transaction: the cross_seed row, and when improved the run's new
  // result (status ok, results, appended starts, samples).
  void WriteCrossSeed(const CrossSeedRecord& record);
  void WriteCrossSeedPass(const std::string& sweep, int pass, int improved_runs, double max_gain_m);
  // Claims the sweep's cross-seeding for (host, pid) until now + lease_s,
  // unless another live claim holds it (not expired, not a gone process of
  // this host); renewing is claiming again.
  bool ClaimCrossSeed(const std::string& sweep, const std::string& host, int64_t pid, double lease_s);
  void ReleaseCrossSeed(const std::string& sweep, const std::string& host, int64_t pid);

  // ---- validation (engine/result/validation_rows.h; validation_store.cpp) ----
  // Replaces the run's validation rows in one transaction.
  void WriteValidation(const RunValidation& v, const std::string& engine_version,
                       const std::string& git_commit);
  // The run's validation rows as stored (empty: never validated).
  std::vector<ValidationRow> ReadValidation(const std::string& key,
                                            double* source_performance_m = nullptr) const;

  // ---- reads for the report (report_reads.cpp): tables of named columns ----
  Table UnsuccessfulRuns() const;    // key, status, error of the failed and infeasible runs
  Table RunCountsByVersion() const;  // engine_version, git_commit, finished runs
  std::vector<std::string> RunKeys() const;  // every run key, sorted
  // The run's samples by k, these TimeSeriesColumns() only (invalid_argument
  // for another name).
  Table SampleColumns(const std::string& key, const std::vector<std::string>& columns) const;
  int64_t ValidationRowCount(const std::string& key) const;
  Table LimitedReplayVerdict(const std::string& key) const;  // performed, verdict
  Table RunRecord(const std::string& key) const;  // the runs row, finished_utc, spec_json last
  Table ResultRecord(const std::string& key) const;      // the results row, every column
  Table SweepMemberships(const std::string& key) const;  // sweep, position
  Table StartRecords(const std::string& key) const;      // the starts rows, by idx
  Table ValidationSummary(const std::string& key) const;  // scenario, kind, dt_s, status, ...
  Table ReplayRecords(const std::string& key) const;      // the MuJoCo rows' replay columns
  // Every sweep's runs in sweep order: sweep, title, key, status, spec_json, performance_m.
  Table SweepCells() const;
  // Every run by key with its result's and its torque-limited replay's columns.
  Table RunsWithResults() const;
  Table RunValues() const;  // key, status, spec_json, finished_at, performance_m
  Table ValidationRecords(const std::string& key) const;  // the validation rows, every column
  // The read-only SELECT of every column of run `key`'s rows of `table`
  // ("results", "starts" by idx, "validation"), for `jumpsweep sql`: where the
  // HTML report points for what it shows cut. `key` is checked (CheckedRunKey);
  // another table is std::invalid_argument.
  static std::string RunRowsSql(const std::string& table, const std::string& key);

  // The run's samples by k, in TimeSeriesColumns() order; NULL -> NaN.
  std::vector<std::vector<double>> Samples(const std::string& key) const;

  // ---- status ----
  // Per sweep (all sweeps when `sweep` is "", plus an entry named "" for
  // runs in no sweep if any). Throws QueryError for an unknown sweep.
  // local_host (this machine's name): count the runs held by its gone
  // processes.
  std::vector<SweepStatus> Summary(const std::string& sweep = "",
                                   const std::string& local_host = "") const;

  // ---- queries ----
  // Runs (optionally of one sweep, in sweep order) left-joined with their
  // results. `where`: "COLUMN OP VALUE" filters, ANDed; OP is one of
  // = != < <= > >= ~ (LIKE). VALUE is always bound as a parameter: a number
  // if it parses as one, else text (matching quotes around it are removed).
  // Columns (also in `columns` and `order_by`, "-col" = descending) are
  // those of v_results plus `key`, or any run key name such as
  // `spring.r_knee` (read from the spec JSON). Empty `columns`: a default
  // set. limit < 0: all rows. Throws QueryError for bad input.
  Table Query(const std::string& sweep, const std::vector<std::string>& where,
              const std::vector<std::string>& columns = {}, const std::string& order_by = "",
              int64_t limit = -1) const;
  // The column names Query accepts besides run key names.
  std::vector<std::string> QueryColumns() const;

 private:
  explicit Store(Database db) : db_(std::move(db)) {}
  Database db_;
  Clock clock_ = NowUnix;
};

}  // namespace jumpsweep::store
