// A sweep run into a database: register it, run what is not finished
// (starting also from the database's stored motions), then cross-seed it.
// What `jumpsweep run` does and the Python module's run_sweep() calls
// (docs/sweeps.md, docs/python.md). Resumable: a rerun skips finished runs.
#pragma once

#include <atomic>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "engine/crossseed/cross_seed.h"
#include "engine/sched/scheduler.h"
#include "engine/store/run_queue.h"
#include "engine/sweep/sweep.h"

namespace jumpsweep::run {

struct SweepRunOptions {
  int jobs = 0;                 // worker threads, 0: all cores
  bool retry_failed = false;
  bool reuse = true;            // start also from stored motions of compatible runs outside the sweep
  bool cross_seed = true;       // skipped for a shard
  int cross_seed_passes = 8;
  std::string shard;            // "I/N" when `sweep` is one shard's runs, else ""
  std::ostream* log = nullptr;  // the run's notes; nullptr: none
  std::function<void(const sched::SchedulerProgress&)> on_progress;
  const std::atomic<bool>* stop = nullptr;  // SIGINT: finished runs kept, in-flight ones pending
};

struct SweepRunReport {
  sched::SchedulerReport runs;           // this process's runs
  crossseed::CrossSeedReport cross_seed;
  bool cross_seeded = false;             // cross-seeding was attempted
  bool interrupted = false;              // during the runs or the cross-seeding
  std::vector<store::Lease> unfinished;  // the sweep's runs held by other processes
  int failed = 0;                        // the sweep's failed runs in the database
};

// `sweep_path` is recorded with the sweep (as given).
SweepRunReport RunSweep(store::Store& db, const Sweep& sweep, const std::string& sweep_path,
                        const SweepRunOptions& options);

}  // namespace jumpsweep::run
