// The sweep scheduler: claims runs from the store, runs them (and their
// multi-starts) in parallel with TBB, and writes each finished run in one
// transaction from this single writer thread.
//
// Safety: a claimed run carries a lease (host, pid, expiry) renewed by a
// heartbeat; a run left `running` by a dead process is reclaimed once its
// lease expires. Finished runs are committed as soon as they finish, so a
// kill at any moment loses only in-flight work.
#pragma once

#include <atomic>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "engine/store/store.h"
#include "engine/sweep/sweep.h"

namespace jumpsweep::sched {

struct SchedulerOptions {
  int jobs = 1;                 // worker threads
  bool retry_failed = false;    // claim `failed` runs too
  double lease_s = 600;         // a claim's lease, s (renewed every heartbeat_s)
  double heartbeat_s = 20;      // lease renewal period, s
  std::string shard;            // "I/N" recorded with each result, or ""
  std::string engine_version, git_commit;
  bool tty = false;             // live progress bar (else plain periodic lines)
  double log_period_s = 15;     // plain progress line period, s
  std::ostream* log = nullptr;  // progress output (nullptr: none)
};

struct SchedulerReport {
  int ok = 0, infeasible = 0, failed = 0;  // finished by this process
  bool interrupted = false;                // stop was requested; in-flight runs released
  double wall_time_s = 0;
};

// Runs the claimable runs among `runs` until none is left or `*stop` turns
// true. `stop` may be nullptr.
SchedulerReport RunAll(store::Store& store, const std::vector<SweepRun>& runs,
                       const SchedulerOptions& options, const std::atomic<bool>* stop);

// The shard of a run key: its first 16 hex digits as an integer, mod n.
// Depends only on the key.
int ShardOf(const std::string& key, int n);

}  // namespace jumpsweep::sched
