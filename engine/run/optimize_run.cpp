#include "engine/run/optimize_run.h"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <algorithm>
#include <optional>
#include <thread>

#include "engine/common/host.h"
#include "engine/crossseed/stored_starts.h"
#include "engine/pipeline/optimize.h"
#include "engine/run/versions.h"
#include "engine/store/results.h"
#include "engine/store/run_queue.h"
#include "engine/store/store.h"

namespace jumpsweep::run {

OptimizeOutput OptimizeRun(const RunSpec& spec, const OptimizeOptions& options) {
  OptimizeOutput out;
  out.key = RunKey(spec);
  const nlohmann::json canonical = CanonicalJson(spec);
  std::optional<store::Store> db;
  std::vector<StoredStart> stored;
  const auto note = [&](const std::string& text) {
    if (options.log) *options.log << "note: " << text << "\n";
  };
  if (!options.db.empty()) {
    db = store::Store::Open(options.db);
    if (options.reuse) {  // the database as it is now, before this run is added
      stored = crossseed::StoredMotions(store::Results(*db).OkWinners()).For(canonical, out.key);
      if (!stored.empty()) {
        note("starting also from " + std::to_string(stored.size()) +
             " stored motion(s) of compatible runs in " + options.db);
      }
    }
    store::RunQueue(*db).AddRuns({{out.key, canonical.dump()}});
    if (!store::RunQueue(*db).ClaimRun({out.key}, /*retry_failed=*/true, HostName(), getpid(),
                                       3600)) {
      const std::optional<RunStatus> st = store::RunQueue(*db).Status(out.key);
      if (st == RunStatus::kOk || st == RunStatus::kInfeasible) {
        note("run " + out.key.substr(0, 12) + " is already " + StatusName(*st) + " in " + options.db +
             "; recomputing without storing");
      } else {
        note("run " + out.key.substr(0, 12) + " is " + (st ? StatusName(*st) : "unknown") +
             " (another process); not storing");
      }
      db.reset();
    }
  }
  const int jobs = options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::max(jobs, 1));
  const auto stopped = [&] { return options.stop && options.stop->load(); };
  // Each task is skipped once a stop is asked for, and the batch then ends
  // the run: tasks in flight finish, none starts.
  const StartRunner runner = [&](int n, const std::function<void(int)>& fn) {
    tbb::parallel_for(0, n, [&](int i) {
      if (stopped()) return;
      fn(i);
      if (options.tasks_done) options.tasks_done->fetch_add(1);
    });
    if (stopped()) throw Interrupted();
  };
  try {
    out.result = Optimize(spec, runner, stored);
  } catch (const Interrupted&) {
    if (db)
      store::RunQueue(*db).ReleaseRuns(
          {out.key});  // pending again, as `run` leaves an interrupted run
    throw;
  }
  if (db) {
    store::Results(*db).Write(out.key, out.result, EngineVersion(), GitCommit(), "");
    out.stored = true;
  }
  return out;
}

nlohmann::json OptimizeJson(const RunSpec& spec, const OptimizeOutput& out) {
  nlohmann::json j = RunResultToJson(out.result, spec);
  j["run_key"] = out.key;
  return j;
}

}  // namespace jumpsweep::run
