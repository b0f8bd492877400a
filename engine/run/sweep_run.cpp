#include "engine/run/sweep_run.h"

#include <unistd.h>

#include <set>
#include <thread>

#include "engine/common/host.h"
#include "engine/crossseed/stored_starts.h"
#include "engine/run/versions.h"
#include "engine/store/results.h"
#include "engine/store/run_queue.h"

namespace jumpsweep::run {

SweepRunReport RunSweep(store::Store& db, const Sweep& sweep, const std::string& sweep_path,
                        const SweepRunOptions& options) {
  SweepRunReport rep;
  store::RunList list;
  std::vector<std::string> keys;
  for (const auto& r : sweep.runs) {
    list.emplace_back(r.key, r.canonical.dump());
    keys.push_back(r.key);
  }
  store::RunQueue(db).RegisterSweep(sweep.name, sweep.title, sweep_path, list);

  sched::SchedulerOptions opt;
  opt.jobs = options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
  opt.retry_failed = options.retry_failed;
  opt.shard = options.shard;
  opt.engine_version = EngineVersion();
  opt.git_commit = GitCommit();
  opt.on_progress = options.on_progress;
  if (options.reuse) {
    // The database's stored motions as they were when the sweep started,
    // never the sweep's own runs (cross-seeding replays those).
    const crossseed::StoredMotions motions(store::Results(db).OkWinners());
    std::set<std::string> own(keys.begin(), keys.end());
    size_t offered = 0;
    for (const auto& r : sweep.runs) {
      std::vector<StoredStart> s = motions.For(r.canonical, r.key, own);
      offered += !s.empty();
      if (!s.empty()) opt.stored[r.key] = std::move(s);
    }
    if (offered > 0 && options.log) {
      *options.log << "sweep " << sweep.name << ": " << offered
                   << " run(s) start also from stored motions of compatible runs outside the sweep\n";
    }
  }
  if (options.log) {
    *options.log << "sweep " << sweep.name << ": " << sweep.runs.size() << " unique runs, database "
                 << db.path() << ", " << opt.jobs << " jobs\n";
  }
  rep.runs = sched::RunAll(db, sweep.runs, opt, options.stop);
  if (rep.runs.interrupted) {
    rep.interrupted = true;
    return rep;
  }
  if (options.cross_seed && options.shard.empty()) {
    crossseed::CrossSeedOptions copt;
    copt.jobs = opt.jobs;
    copt.max_passes = options.cross_seed_passes;
    copt.log = options.log;
    copt.host = HostName();
    copt.pid = getpid();
    rep.cross_seed = crossseed::CrossSeed(db, sweep.name, sweep.runs, copt, options.stop);
    rep.cross_seeded = true;
    if (rep.cross_seed.interrupted) {
      rep.interrupted = true;
      return rep;
    }
  }
  for (const auto& [k, s] : store::RunQueue(db).Statuses(keys))
    rep.failed += s == RunStatus::kFailed;
  rep.unfinished = store::RunQueue(db).UnfinishedRuns(keys, HostName());
  return rep;
}

}  // namespace jumpsweep::run
