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
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "engine/pipeline/optimize.h"
#include "engine/store/store.h"
#include "engine/sweep/sweep.h"

namespace jumpsweep::sched {

// Where RunAll stands, for a progress display (the CLI's bar and ETA).
struct SchedulerProgress {
  int ok = 0, infeasible = 0, failed = 0;  // finished by this process
  int running = 0;                          // claimed by this process, in flight
  int to_run = 0;      // unfinished runs among `runs` when RunAll started
  double elapsed_s = 0;  // since RunAll started, s
  bool final = false;    // the last report, after the loop
};

struct SchedulerOptions {
  int jobs = 1;                 // worker threads
  bool retry_failed = false;    // claim `failed` runs too
  double lease_s = 600;         // a claim's lease, s (renewed every heartbeat_s)
  double heartbeat_s = 20;      // lease renewal period, s
  std::string shard;            // "I/N" recorded with each result, or ""
  std::string engine_version, git_commit;
  // Called from RunAll's thread after every turn of its loop (about every
  // 50 ms, and whenever runs finish), and once with `final` at the end.
  std::function<void(const SchedulerProgress&)> on_progress;
  // Stored motions each run also starts from, by run key (none if absent):
  // engine/crossseed/stored_starts.h.
  std::map<std::string, std::vector<StoredStart>> stored;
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
