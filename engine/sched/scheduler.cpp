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
#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include "engine/common/host.h"
#include "engine/pipeline/optimize.h"
#include "engine/store/results.h"
#include "engine/store/run_queue.h"

namespace jumpsweep::sched {
namespace {

using Clock = std::chrono::steady_clock;

// Thrown by a run's start runner once the scheduler cancels its workers:
// the run stops at its next batch of starts or generation, unrecorded.
struct Cancelled {};

// Everything a worker task touches, owned jointly by the tasks and RunAll,
// so that no task ever reaches into RunAll's frame or its caller's (the
// sweep's specs, the options): a task that outlives RunAll (abandoned on
// an interrupt, the process exiting right after) touches only this.
struct WorkerState {
  tbb::concurrent_queue<store::FinishedRun> finished;
  std::mutex wake_mutex;
  std::condition_variable wake;  // a run finished
  std::atomic<bool> cancel{false};
  std::string engine_version, git_commit, shard;
};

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
  store::RunQueue queue(store);
  store::Results results(store);
  std::map<std::string, const RunSpec*> spec_of;  // read by this thread only; tasks copy theirs
  std::vector<std::string> candidates;
  for (const auto& r : runs) {
    spec_of[r.key] = &r.spec;
    candidates.push_back(r.key);
  }
  // Left to do at the start (for a progress display): not yet finished.
  int remaining = 0;
  for (const auto& [key, status] : queue.Statuses(candidates)) {
    if (!IsFinished(status) || (opt.retry_failed && status == RunStatus::kFailed)) ++remaining;
  }
  // The runs execute in an arena of `jobs` slots none of which is reserved
  // for this thread (it only claims and writes, and would otherwise keep a
  // slot idle). Heap-allocated: on interrupt they are abandoned with their
  // tasks still running (the process exits right after), never destroyed mid-run.
  auto* arena = new tbb::task_arena(jobs, /*reserved_for_masters=*/0);
  auto* tasks = new tbb::task_group;
  const auto state = std::make_shared<WorkerState>();
  state->engine_version = opt.engine_version;
  state->git_commit = opt.git_commit;
  state->shard = opt.shard;
  std::set<std::string> in_flight;
  auto last_beat = Clock::now();
  bool exhausted = false;
  // Two runs per worker in flight, so a worker never waits for the writer.
  const int target_in_flight = 2 * jobs;
  std::exception_ptr failure;  // a claim, heartbeat or commit failed (or worse)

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

  // Each turn is a try block: whatever fails in it (mostly the database:
  // a claim, a heartbeat or a commit) stops the loop, and the workers with it.
  for (;;) try {
    if (stop && stop->load()) {
      state->cancel = true;  // abandoned tasks stop at their next batch
      std::vector<std::string> keys(in_flight.begin(), in_flight.end());
      queue.ReleaseRuns(keys);
      rep.interrupted = true;
      break;
    }
    // Claim up to the parallelism.
    if (!exhausted && static_cast<int>(in_flight.size()) < target_in_flight) {
      std::vector<std::string> open;
      for (const auto& k : candidates) {
        if (!in_flight.count(k)) open.push_back(k);
      }
      const auto claimed =
          queue.ClaimRuns(open, target_in_flight - static_cast<int>(in_flight.size()),
                          opt.retry_failed, host, pid, opt.lease_s);
      if (claimed.empty()) exhausted = true;
      for (const auto& key : claimed) {
        in_flight.insert(key);
        const auto it = opt.stored.find(key);
        std::vector<StoredStart> stored = it == opt.stored.end() ? std::vector<StoredStart>{} : it->second;
        arena->execute([&, key] { tasks->run([spec = *spec_of.at(key), key, state, stored = std::move(stored)] {
          store::FinishedRun f;
          f.key = key;
          try {
            f.result = Optimize(spec, [&state](int n, const std::function<void(int)>& fn) {
              if (state->cancel) throw Cancelled();
              tbb::parallel_for(0, n, [&](int i) {
                if (!state->cancel) fn(i);
              });
              if (state->cancel) throw Cancelled();  // some starts skipped: not a result
            }, stored);
          } catch (const Cancelled&) {
            return;
          } catch (const std::exception& e) {
            // Never let a task end without a result: the run would stay in
            // flight forever. Recorded as the run's failure.
            f.result = RunResult();
            f.result.status = RunStatus::kFailed;
            f.result.error = std::string("internal error: ") + e.what();
          }
          f.engine_version = state->engine_version;
          f.git_commit = state->git_commit;
          f.shard = state->shard;
          {
            std::lock_guard<std::mutex> lock(state->wake_mutex);
            state->finished.push(std::move(f));
          }
          state->wake.notify_one();
        }); });
      }
    }
    // Commit what finished, each run complete in one transaction.
    std::vector<store::FinishedRun> batch;
    store::FinishedRun f;
    while (state->finished.try_pop(f)) batch.push_back(std::move(f));
    if (!batch.empty()) {
      results.WriteBatch(batch);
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
      queue.RenewLeases(std::vector<std::string>(in_flight.begin(), in_flight.end()), host, pid,
                        opt.lease_s);
      last_beat = Clock::now();
    }
    progress(false);
    if (!in_flight.empty()) {
      // Sleep until a run finishes (or 50 ms pass, for the heartbeat, the
      // stop flag and the progress line).
      std::unique_lock<std::mutex> lock(state->wake_mutex);
      state->wake.wait_for(lock, std::chrono::milliseconds(50),
                           [&] { return !state->finished.empty(); });
    }
  } catch (...) {
    // A full disk, an I/O error, a lost lock, ... What is committed stays;
    // what is not is redone by a later run.
    failure = std::current_exception();
    break;
  }
  if (failure) {
    // Stop the workers (queued runs never start, running ones stop at
    // their next batch of starts) and wait for them, so none outlives the
    // sweep it reads; then give their runs back.
    state->cancel = true;
    tasks->cancel();
    arena->execute([&] { tasks->wait(); });
    delete tasks;
    delete arena;
    const int committed = rep.ok + rep.infeasible + rep.failed;
    std::string released;
    try {
      queue.ReleaseRuns(std::vector<std::string>(in_flight.begin(), in_flight.end()));
      released = std::to_string(in_flight.size()) + " unfinished run(s) returned to pending";
    } catch (const store::DbError& e) {
      released = "the " + std::to_string(in_flight.size()) +
                 " unfinished run(s) could not be returned to pending (" + e.what() +
                 "): they stay leased by this process, and the next run on this host "
                 "reclaims them at once";
    }
    progress(true);
    try {
      std::rethrow_exception(failure);
    } catch (const store::DbError& e) {
      throw store::DbError("writing to " + store.path() + " failed: " + e.what() + "; stopped. " +
                               std::to_string(committed) +
                               " run(s) committed by this process are kept; " + released,
                           e.code());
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
