// Cross-seeding's record (engine/crossseed/): each pass's rows per run
// (the winner before and after, the donor, the new result when improved),
// the passes finished, and the one claim on a sweep's cross-seeding.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/result/run_result.h"
#include "engine/store/store.h"

namespace jumpsweep::store {

// A run's winner at some point of cross-seeding.
struct Winner {
  std::string key;
  RunStatus status = RunStatus::kPending;
  std::optional<double> performance;  // its value, m; nullopt: no feasible motion
  std::vector<double> free_points;    // rad; empty: none
  // Co-design: the design values the winner was judged with (empty: the
  // run has no design keys).
  std::vector<std::pair<std::string, double>> design;
};

// One run's outcome of one cross-seeding pass (a cross_seed row).
struct CrossSeedRecord {
  std::string sweep, run_key;
  int pass = 0;
  Winner before, after;
  bool improved = false;
  std::string donor_key;   // improved: whose winner gave it
  // replays: the donors offered; feasible_replays: the feasible ones among
  // those judged by the final judge (best value at h first, until `polish`
  // are feasible: crossseed/cross_seed.cpp); polished: those polished.
  int replays = 0, feasible_replays = 0, polished = 0;
  double wall_time_s = 0;  // s
  RunResult result;        // improved: the new result; starts are the rows to append
};

class CrossSeedLog {
 public:
  explicit CrossSeedLog(Store& store) : store_(store) {}

  // The sweep's runs' winners as of the end of pass `pass` (0: before any
  // pass, i.e. each run's own search), in sweep order. A run without a row
  // of that pass (one added to the sweep later) is as its next pass found
  // it, or as its result is when it has no row yet.
  std::vector<Winner> FrozenWinners(const std::string& sweep, int pass) const;
  // Keys of the sweep's runs that have a cross_seed row for `pass`, sorted.
  std::vector<std::string> Done(const std::string& sweep, int pass) const;
  // The highest finished pass of the sweep (0: none), and its max gain, m.
  std::pair<int, double> LastPass(const std::string& sweep) const;

  // One transaction: the cross_seed row (finished_at = now), and when
  // improved the run's new result (status ok, results, appended starts,
  // samples).
  void Write(const CrossSeedRecord& record);
  // Marks the sweep's pass finished: how many runs it improved and by how
  // much at most, m.
  void WritePass(const std::string& sweep, int pass, int improved_runs, double max_gain_m);

  // Claims the sweep's cross-seeding for (host, pid) until now + lease_s
  // (s), unless another live claim holds it (not expired, not a gone
  // process of this host); renewing is claiming again. False: held.
  bool Claim(const std::string& sweep, const std::string& host, int64_t pid, double lease_s);
  // Drops (host, pid)'s claim on the sweep, if it holds one.
  void Release(const std::string& sweep, const std::string& host, int64_t pid);

 private:
  Store& store_;
};

}  // namespace jumpsweep::store
