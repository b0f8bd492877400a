// Cross-seeding over a sweep (the runs' searches help each other).
//
// The joints are prescribed, so a motion (its free control points) does not
// depend on the spring: any run's winner can be replayed on every other run
// with the same task, masses, timing, limits and spline layout (its group),
// where only the motor torques, and so feasibility, differ. A run beaten by
// such a replay has a search failure, not a design effect.
//
// Pass p (1, 2, ...): every run of the sweep replays the winners of the
// other runs of its group as they were at the end of pass p - 1 (frozen:
// a pass never sees its own improvements, so the result does not depend on
// order or thread count), LM-polishes its `polish` best feasible replays,
// and keeps the best if it beats its value by more than `tolerance_m`.
// Passes repeat until one improves no run (then no run is beaten by another
// run's winner replayed on it by more than tolerance_m), or `max_passes`.
//
// Each run's pass is written in one transaction as it finishes (a
// cross_seed row, and the improved result), so a kill loses only runs in
// flight, and a rerun resumes the pass where it stopped.
#pragma once

#include <atomic>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "engine/store/cross_seed_log.h"
#include "engine/sweep/sweep.h"

namespace jumpsweep::crossseed {

struct CrossSeedOptions {
  int jobs = 1;
  int max_passes = 8;
  double tolerance_m = 1e-4;   // an improvement must exceed this (0.1 mm)
  int polish = 2;              // best feasible replays polished per run and pass
  std::ostream* log = nullptr;
  std::string host;            // this process, for the sweep's cross-seeding claim
  int64_t pid = 0;
  double lease_s = 600;
};

struct CrossSeedReport {
  int passes = 0;              // finished passes (in all, this process or before)
  bool converged = false;      // the last pass improved nothing
  int improved = 0;            // run improvements made by this process
  bool interrupted = false;
  std::string skipped;         // non-empty: why nothing was done
};

// The group of a run: its canonical keys of the motion role (KeyRole in
// spec/run_keys.h), without the cell's (robot, spring.*, `design`, and
// `robust`: a replay is judged by the target run's own rules, its worst case
// for a robust run), the search's and the seed, which do not change the
// motion's performance or what a replay means. Runs with equal group keys
// can replay each other.
std::string GroupKey(const nlohmann::json& canonical);

CrossSeedReport CrossSeed(store::Store& db, const std::string& sweep, const std::vector<SweepRun>& runs,
                          const CrossSeedOptions& options, const std::atomic<bool>* stop);

}  // namespace jumpsweep::crossseed
