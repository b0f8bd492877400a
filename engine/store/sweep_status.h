// `jumpsweep status`: per sweep, its runs by status, the time they took,
// failures, stale and dead leases, and the workers that ran them.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "engine/store/store.h"

namespace jumpsweep::store {

// One sweep's status (name "" = the runs that are in no sweep).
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

// Per sweep by name (all sweeps when `sweep` is "", plus an entry named ""
// for the runs in no sweep if any). Throws QueryError for an unknown sweep.
// local_host (this machine's name): count the runs held by its gone
// processes. Leases are judged at store.Now().
std::vector<SweepStatus> SweepStatuses(const Store& store, const std::string& sweep = "",
                                       const std::string& local_host = "");

}  // namespace jumpsweep::store
