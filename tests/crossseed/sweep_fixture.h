// Small sweeps on a real SQLite file for the cross-seeding tests: a run from
// its keys, a sweep registered and run, and its cross-seeding (2 jobs each).
#pragma once

#include <string>
#include <vector>

#include "engine/crossseed/cross_seed.h"
#include "engine/sched/scheduler.h"
#include "engine/store/run_queue.h"

namespace jumpsweep::testing {

inline SweepRun MakeRun(const nlohmann::json& keys) {
  SweepRun r;
  r.spec = ResolveRunSpec(keys);
  r.canonical = CanonicalJson(r.spec);
  r.key = RunKey(r.spec);
  return r;
}

// Registers `runs` as sweep `name` and runs them all.
inline void RegisterAndRun(store::Store& db, const std::string& name, const std::vector<SweepRun>& runs) {
  store::RunList list;
  for (const auto& r : runs) list.emplace_back(r.key, r.canonical.dump());
  store::RunQueue(db).RegisterSweep(name, "", "", list);
  sched::SchedulerOptions opt;
  opt.jobs = 2;
  sched::RunAll(db, runs, opt, nullptr);
}

inline crossseed::CrossSeedOptions TestCrossSeedOptions() {
  crossseed::CrossSeedOptions opt;
  opt.jobs = 2, opt.host = "test", opt.pid = 1;
  return opt;
}

}  // namespace jumpsweep::testing
