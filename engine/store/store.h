// The SQLite results store (docs/database.md): one open database and the
// clock its times are read from. The schema is schema/*.sql (documented
// there, column units in comments). What the database holds is read and
// written through one class per concern, each a view of a Store that must
// not outlive it:
//   run_queue.h       sweeps and runs as work: registering, status, claims and leases
//   results.h         finished runs: results, starts, samples; the stored winners
//   cross_seed_log.h  cross-seeding: frozen winners, pass rows, the sweep's claim
//   queries.h         `jumpsweep query` and run and sweep lookups
//   sweep_status.h    `jumpsweep status`
//   report_reads.h    the report's tables
//   validations.h     the validation rows
// and, on connections of their own, read_only_sql.h (`jumpsweep sql`) and
// merge.h (`jumpsweep merge`).
//
// One Store per thread: neither it nor its views are thread-safe, the
// caller serializes. Several processes (or threads, each with its own
// Store) may share one database file on a local disk: writes take the
// write lock with BEGIN IMMEDIATE and wait for each other.
#pragma once

#include <functional>
#include <string>
#include <utility>

#include "engine/store/sqlite.h"

namespace jumpsweep::store {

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

 private:
  explicit Store(Database db) : db_(std::move(db)) {}
  Database db_;
  Clock clock_ = NowUnix;
};

}  // namespace jumpsweep::store
