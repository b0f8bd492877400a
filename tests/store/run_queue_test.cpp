// RunQueue: registering sweeps and runs, claims and leases, on real database files.
#include "engine/store/run_queue.h"

#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <map>
#include <set>
#include <thread>

#include "engine/store/cross_seed_log.h"
#include "engine/store/process.h"
#include "engine/store/queries.h"
#include "engine/store/results.h"
#include "engine/store/sweep_status.h"
#include "tests/store/store_fixture.h"

using namespace jumpsweep;
using namespace jumpsweep::store;
using namespace jumpsweep::store_test;

TEST_CASE("RegisterSweep is idempotent, shares runs, never touches existing ones") {
  TempDir dir;
  Store s = Store::Open(dir.File("r.db"));
  const RunList a = Runs({5000, 10000, 15000});
  const RunList b = {a[1], Run(20000)};
  RunQueue(s).RegisterSweep("a", "Sweep A", "sweeps/a.json", a);
  RunQueue(s).RegisterSweep("a", "Sweep A", "sweeps/a.json", a);
  RunQueue(s).RegisterSweep("b", "Sweep B", "sweeps/b.json", b);
  CHECK(Count(s, "SELECT count(*) FROM runs") == 4);
  CHECK(Count(s, "SELECT count(*) FROM sweep_runs") == 5);
  CHECK(Count(s, "SELECT count(*) FROM sweeps") == 2);
  CHECK(Queries(s).SweepKeys("a") == std::vector<std::string>{a[0].first, a[1].first, a[2].first});
  CHECK(Queries(s).SweepKeys("b") == std::vector<std::string>{a[1].first, b[1].first});
  CHECK_THROWS_AS(Queries(s).SweepKeys("nope"), QueryError);

  REQUIRE(RunQueue(s).ClaimRun({a[1].first}, false, "h", 1, 60) == a[1].first);
  Results(s).Write(a[1].first, MakeResult("ok", 0.3), "0.1.0", "abc", "");
  RunQueue(s).RegisterSweep("a", "Sweep A v2", "sweeps/a.json", a);
  CHECK(RunQueue(s).Status(a[1].first) == RunStatus::kOk);
  CHECK(RunQueue(s).Statuses({a[0].first, a[1].first, "missing"}) ==
        std::map<std::string, RunStatus>{{a[0].first, RunStatus::kPending},
                                         {a[1].first, RunStatus::kOk}});
  CHECK(Queries(s).SpecJson(a[0].first) == a[0].second);
  CHECK(Queries(s).ResolveKey(a[0].first.substr(0, 10)) == a[0].first);
  CHECK_THROWS_AS(Queries(s).ResolveKey("zz"), QueryError);
  CHECK(std::get<std::string>(
            Select(s.db(), "SELECT title FROM sweeps WHERE name = 'a'").rows[0][0]) ==
        "Sweep A v2");

  const auto summary = SweepStatuses(s);
  REQUIRE(summary.size() == 2);
  CHECK(summary[0].name == "a");
  CHECK(summary[0].total == 3);
  CHECK(summary[0].counts.at("ok") == 1);
  CHECK(summary[0].counts.at("pending") == 2);
  CHECK(summary[0].wall_time_s == 1.5);
  REQUIRE(summary[0].workers.size() == 1);
  CHECK(summary[0].workers[0].host == "h");
  CHECK(summary[0].workers[0].finished == 1);
  CHECK_THROWS_AS(SweepStatuses(s, "nope"), QueryError);
}

TEST_CASE("claims, leases, reclaim after expiry, release") {
  TempDir dir;
  Store s = Store::Open(dir.File("c.db"));
  const RunList runs = Runs({1000, 2000, 3000});
  RunQueue(s).RegisterSweep("c", "", "", runs);
  const std::vector<std::string> keys = {runs[0].first, runs[1].first, runs[2].first};

  CHECK(RunQueue(s).ClaimRun(keys, false, "h1", 11, 60) == keys[0]);
  CHECK(RunQueue(s).ClaimRun(keys, false, "h2", 22, 60) == keys[1]);  // keys[0] is leased
  Table row =
      Select(s.db(), "SELECT status, host, pid, attempts FROM runs WHERE key = ?", {keys[0]});
  CHECK(row.rows[0] ==
        std::vector<Value>{std::string("running"), std::string("h1"), int64_t{11}, int64_t{1}});
  CHECK(RunQueue(s).RenewLeases({keys[0], keys[1]}, "h1", 11, 60) == 1);  // only its own

  // A worker that stops renewing loses its runs to the next claimer: its
  // 50 ms lease expires on the store's clock, 150 ms on.
  double now = NowUnix();
  s.SetClock([&now] { return now; });
  CHECK(RunQueue(s).ClaimRun({keys[2]}, false, "h1", 11, 0.05) == keys[2]);
  CHECK(!RunQueue(s).ClaimRun({keys[2]}, false, "h2", 22, 60));
  now += 0.04;
  CHECK(!RunQueue(s).ClaimRun({keys[2]}, false, "h2", 22, 60));  // not yet
  now += 0.11;
  CHECK(SweepStatuses(s, "c")[0].stale_running == 1);
  CHECK(RunQueue(s).ClaimRun({keys[2]}, false, "h2", 22, 60) == keys[2]);
  CHECK(Count(s, "SELECT attempts FROM runs WHERE key = ?", {keys[2]}) == 2);
  CHECK(RunQueue(s).RenewLeases({keys[2]}, "h1", 11, 60) == 0);  // lost

  RunQueue(s).ReleaseRuns(keys);
  CHECK(Count(s, "SELECT count(*) FROM runs WHERE status = 'pending'") == 3);
  CHECK(RunQueue(s).ClaimRuns(keys, 2, false, "h", 1, 60) ==
        std::vector<std::string>{keys[0], keys[1]});
  CHECK(RunQueue(s).ClaimRuns(keys, 5, false, "h", 1, 60) == std::vector<std::string>{keys[2]});
  CHECK(RunQueue(s).ClaimRuns(keys, 5, false, "h", 1, 60).empty());

  // Failed runs only with retry_failed; finished runs are never released.
  Results(s).Write(keys[0], MakeResult("failed", 0), "v", "c", "");
  Results(s).Write(keys[1], MakeResult("ok", 0.2), "v", "c", "");
  RunQueue(s).ReleaseRuns(keys);
  CHECK(RunQueue(s).Status(keys[0]) == RunStatus::kFailed);
  CHECK(RunQueue(s).Status(keys[1]) == RunStatus::kOk);
  CHECK(RunQueue(s).ClaimRun(keys, false, "h", 1, 60) == keys[2]);
  CHECK(!RunQueue(s).ClaimRun(keys, false, "h", 1, 60));
  CHECK(RunQueue(s).ClaimRun(keys, true, "h", 1, 60) == keys[0]);
}

TEST_CASE(
    "a lease of this host whose process is gone is reclaimed at once; a reused pid holds none") {
  const int64_t me = getpid();
  const std::string mine = ProcessIdentity(me);
  REQUIRE(!mine.empty());
  CHECK(!LocalProcessGone(me, mine));
  CHECK(!LocalProcessGone(me, ""));  // unknown identity: judged by the pid
  CHECK(LocalProcessGone(me, "1@" + mine.substr(mine.find('@') + 1)));  // the pid, another process
  CHECK(!LocalProcessGone(0, ""));                                      // not a pid
  // A real child: alive, then killed (a zombie until reaped), then reaped.
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    pause();
    _exit(0);
  }
  const std::string child_id = ProcessIdentity(child);
  CHECK(!child_id.empty());
  CHECK(!LocalProcessGone(child, child_id));
  TempDir dir;
  Store s = Store::Open(dir.File("l.db"));
  const RunList runs = Runs({1000, 2000});
  RunQueue(s).RegisterSweep("l", "", "", runs);
  const std::string a = runs[0].first, b = runs[1].first;
  REQUIRE(RunQueue(s).ClaimRun({a}, false, "here", child, 600) == a);
  REQUIRE(RunQueue(s).ClaimRun({b}, false, "there", child, 600) == b);
  CHECK(Count(s, "SELECT count(*) FROM runs WHERE pid_start = ?", {child_id}) == 2);
  CHECK(!RunQueue(s).ClaimRun({a, b}, false, "here", me, 60));  // its holder is alive
  CHECK(SweepStatuses(s, "l", "here")[0].dead_local_running == 0);
  kill(child, SIGKILL);
  for (int i = 0; i < 200 && ProcessIdentity(child) == child_id; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  CHECK(ProcessIdentity(child).empty());  // a zombie has no identity
  CHECK(LocalProcessGone(child, child_id));
  const SweepStatus st = SweepStatuses(s, "l", "here")[0];
  CHECK(st.dead_local_running == 1);
  CHECK(st.dead_local_pids == std::vector<int64_t>{child});
  CHECK(SweepStatuses(s, "l")[0].dead_local_running == 0);  // no local host given: not judged
  waitpid(child, nullptr, 0);
  CHECK(LocalProcessGone(child, child_id));
  // Reclaimed at once by a claimer of the same host; the other host's lease
  // is not judged here and waits for its expiry.
  CHECK(RunQueue(s).ClaimRuns({a, b}, 2, false, "here", me, 60) == std::vector<std::string>{a});
  CHECK(Count(s, "SELECT attempts FROM runs WHERE key = ?", {a}) == 2);
  CHECK(Count(s, "SELECT count(*) FROM runs WHERE key = ? AND pid_start = ?", {a, mine}) == 1);
  const std::vector<Lease> left = RunQueue(s).UnfinishedRuns({a, b}, "here");
  REQUIRE(left.size() == 2);
  CHECK(left[1].host == "there");
  CHECK(!left[1].holder_gone);
  // The cross-seeding claim likewise.
  CHECK(CrossSeedLog(s).Claim("l", "there", child, 600));
  CHECK(!CrossSeedLog(s).Claim("l", "here", me, 600));  // another host's lease: waits
  CrossSeedLog(s).Release("l", "there", child);
  CHECK(CrossSeedLog(s).Claim("l", "here", child, 600));  // held by a process of this host...
  CHECK(CrossSeedLog(s).Claim("l", "here", me, 600));     // ... that is gone: reclaimed at once
}

TEST_CASE("two threads with their own Store never claim the same run") {
  TempDir dir;
  const std::string path = dir.File("t.db");
  RunList runs;
  for (int i = 0; i < 60; ++i) runs.push_back(Run(1000 + i));
  std::vector<std::string> keys;
  for (const auto& r : runs) keys.push_back(r.first);
  RegisterIn(path, "t", "", "", runs);

  std::vector<std::string> claimed[2];
  std::atomic<int> errors{0};
  auto worker = [&](int id) {
    try {
      Store s = Store::Open(path);
      for (;;) {
        auto batch = RunQueue(s).ClaimRuns(keys, 1 + id, false, "host", id, 60);
        if (batch.empty()) break;
        for (const auto& k : batch) {
          claimed[id].push_back(k);
          Results(s).Write(k, MakeResult("ok", 0.1), "v", "c", "");
        }
      }
    } catch (const std::exception& e) {
      MESSAGE(e.what());
      ++errors;
    }
  };
  std::thread t0(worker, 0), t1(worker, 1);
  t0.join();
  t1.join();
  CHECK(errors == 0);
  std::set<std::string> all(claimed[0].begin(), claimed[0].end());
  for (const auto& k : claimed[1]) CHECK(all.insert(k).second);  // disjoint
  CHECK(all.size() == keys.size());
  Store s = Store::Open(path, true);
  CHECK(Count(s, "SELECT count(*) FROM runs WHERE status = 'ok' AND attempts = 1") == 60);
}
