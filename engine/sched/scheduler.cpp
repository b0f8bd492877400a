#include "engine/sched/scheduler.h"

#include <tbb/concurrent_queue.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "engine/common/host.h"
#include "engine/opt/optimizer.h"

namespace jumpsweep::sched {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

int ShardOf(const std::string& key, int n) {
  const uint64_t x = std::stoull(key.substr(0, 16), nullptr, 16);
  return static_cast<int>(x % static_cast<uint64_t>(n));
}

SchedulerReport RunAll(store::Store& store, const std::vector<SweepRun>& runs,
                       const SchedulerOptions& opt, const std::atomic<bool>* stop) {
  const auto t0 = Clock::now();
  SchedulerReport rep;
  const int jobs = std::max(opt.jobs, 1);
  // The calling thread only claims, writes and sleeps; it never joins the
  // task group, so TBB needs `jobs` worker threads besides it.
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, jobs + 1);
  const std::string host = HostName();
  const int64_t pid = getpid();
  std::map<std::string, const RunSpec*> spec_of;
  std::vector<std::string> candidates;
  for (const auto& r : runs) {
    spec_of[r.key] = &r.spec;
    candidates.push_back(r.key);
  }
  // Left to do at the start (for a progress display): not yet finished.
  int remaining = 0;
  for (const auto& [key, status] : store.Statuses(candidates)) {
    if (!IsFinished(status) || (opt.retry_failed && status == RunStatus::kFailed)) ++remaining;
  }
  // The runs execute in an arena of `jobs` slots none of which is reserved
  // for this thread (it only claims and writes, and would otherwise keep a
  // slot idle). Heap-allocated: on interrupt they are abandoned with their
  // tasks still running (the process exits right after), never destroyed mid-run.
  auto* arena = new tbb::task_arena(jobs, /*reserved_for_masters=*/0);
  auto* tasks = new tbb::task_group;
  tbb::concurrent_queue<store::FinishedRun> finished;
  std::set<std::string> in_flight;
  auto last_beat = Clock::now();
  bool exhausted = false;
  // Two runs per worker in flight, so a worker never waits for the writer.
  const int target_in_flight = 2 * jobs;
  std::mutex wake_mutex;
  std::condition_variable wake;  // a run finished

  auto progress = [&](bool final) {
    if (!opt.on_progress) return;
    SchedulerProgress p;
    p.ok = rep.ok;
    p.infeasible = rep.infeasible;
    p.failed = rep.failed;
    p.running = static_cast<int>(in_flight.size());
    p.to_run = remaining;
    p.elapsed_s = Since(t0);
    p.final = final;
    opt.on_progress(p);
  };

  for (;;) {
    if (stop && stop->load()) {
      std::vector<std::string> keys(in_flight.begin(), in_flight.end());
      store.ReleaseRuns(keys);
      rep.interrupted = true;
      break;
    }
    // Claim up to the parallelism.
    if (!exhausted && static_cast<int>(in_flight.size()) < target_in_flight) {
      std::vector<std::string> open;
      for (const auto& k : candidates) {
        if (!in_flight.count(k)) open.push_back(k);
      }
      const auto claimed = store.ClaimRuns(open, target_in_flight - static_cast<int>(in_flight.size()),
                                           opt.retry_failed, host, pid, opt.lease_s);
      if (claimed.empty()) exhausted = true;
      for (const auto& key : claimed) {
        in_flight.insert(key);
        const RunSpec* spec = spec_of.at(key);
        arena->execute([&, spec, key] { tasks->run([spec, key, &finished, &opt, &wake_mutex, &wake] {
          store::FinishedRun f;
          f.key = key;
          f.result = Optimize(*spec, [](int n, const std::function<void(int)>& fn) {
            tbb::parallel_for(0, n, [&](int i) { fn(i); });
          });
          f.engine_version = opt.engine_version;
          f.git_commit = opt.git_commit;
          f.shard = opt.shard;
          {
            std::lock_guard<std::mutex> lock(wake_mutex);
            finished.push(std::move(f));
          }
          wake.notify_one();
        }); });
      }
    }
    // Commit what finished, each run complete in one transaction.
    std::vector<store::FinishedRun> batch;
    store::FinishedRun f;
    while (finished.try_pop(f)) batch.push_back(std::move(f));
    if (!batch.empty()) {
      store.WriteResults(batch);
      for (const auto& b : batch) {
        in_flight.erase(b.key);
        if (b.result.status == RunStatus::kOk) ++rep.ok;
        else if (b.result.status == RunStatus::kInfeasible) ++rep.infeasible;
        else ++rep.failed;
      }
      exhausted = false;  // claim again: others may have released runs
      progress(false);
      continue;
    }
    if (in_flight.empty() && exhausted) break;
    if (Since(last_beat) >= opt.heartbeat_s && !in_flight.empty()) {
      store.RenewLeases(std::vector<std::string>(in_flight.begin(), in_flight.end()), host, pid,
                        opt.lease_s);
      last_beat = Clock::now();
    }
    progress(false);
    if (!in_flight.empty()) {
      // Sleep until a run finishes (or 50 ms pass, for the heartbeat, the
      // stop flag and the progress line).
      std::unique_lock<std::mutex> lock(wake_mutex);
      wake.wait_for(lock, std::chrono::milliseconds(50), [&] { return !finished.empty(); });
    }
  }
  if (!rep.interrupted) {
    arena->execute([&] { tasks->wait(); });
    delete tasks;
    delete arena;
  }
  rep.wall_time_s = Since(t0);
  progress(true);
  return rep;
}

}  // namespace jumpsweep::sched
