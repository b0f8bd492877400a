// The scheduler on a real SQLite file whose writes start failing mid-sweep
// (SQLite's own SQLITE_FULL, from PRAGMA max_page_count): it stops its
// workers, keeps what was committed, gives back what was not, and a rerun
// finishes the sweep. Build with scripts/sanitize.sh to check, under
// AddressSanitizer, that no worker outlives the sweep it reads.
#include "engine/sched/scheduler.h"

#include <doctest/doctest.h>

#include <chrono>
#include <thread>

#include "engine/store/run_queue.h"
#include "tests/temp_dir.h"

using namespace jumpsweep;
using jumpsweep::testing::TempDir;

namespace {

// n cheap runs (a short global search of one round, one LM start), distinct springs.
std::vector<SweepRun> CheapRuns(int n) {
  std::vector<SweepRun> runs;
  for (int i = 0; i < n; ++i) {
    SweepRun r;
    r.spec = ResolveRunSpec({{"search.evaluations", 240},
                             {"search.rounds", 1},
                             {"search.polish", 1},
                             {"starts", 1},
                             {"solver.max_iterations", 20},
                             {"spring.stiffness", 1000.0 * (i + 1)}});
    r.canonical = CanonicalJson(r.spec);
    r.key = RunKey(r.spec);
    runs.push_back(r);
  }
  return runs;
}

store::RunList ListOf(const std::vector<SweepRun>& runs) {
  store::RunList list;
  for (const auto& r : runs) list.emplace_back(r.key, r.canonical.dump());
  return list;
}

int64_t Count(store::Store& s, const std::string& sql) {
  return std::get<int64_t>(store::Select(s.db(), sql).rows.at(0).at(0));
}

}  // namespace

TEST_CASE("a commit that fails mid-sweep stops the workers and keeps every committed run") {
  TempDir dir("scheduler_test");
  const std::string path = dir.File("full.db");
  const int n = 12;
  sched::SchedulerOptions opt;
  opt.jobs = 2;
  std::string message;
  {
    std::vector<SweepRun> runs = CheapRuns(n);
    store::Store s = store::Store::Open(path);
    store::RunQueue(s).RegisterSweep("full", "", "", ListOf(runs));
    // Room for a few runs' rows (each ~13 pages), then SQLITE_FULL.
    const int64_t pages = Count(s, "PRAGMA page_count");
    s.db().Exec("PRAGMA max_page_count = " + std::to_string(pages + 40));
    try {
      sched::RunAll(s, runs, opt, nullptr);
      FAIL("RunAll should report the failed commit");
    } catch (const store::DbError& e) {
      message = e.what();
    }
    // Nothing may still run: the runs (and their specs) go away now, and a
    // worker still reading them would be a use after free.
    runs.clear();
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  }
  INFO(message);
  CHECK(message.find("database or disk is full") != std::string::npos);
  CHECK(message.find("committed by this process are kept") != std::string::npos);
  CHECK(message.find("returned to pending") != std::string::npos);
  {
    store::Store s = store::Store::Open(path);
    const int64_t finished =
        Count(s, "SELECT count(*) FROM runs WHERE status IN ('ok', 'infeasible', 'failed')");
    CHECK(finished >= 1);
    CHECK(finished < n);
    CHECK(Count(s, "SELECT count(*) FROM runs WHERE status = 'running'") ==
          0);  // claims given back
    CHECK(Count(s, "SELECT count(*) FROM runs WHERE status = 'pending'") == n - finished);
    // Every committed run is complete: its results row and its time series.
    CHECK(Count(s, "SELECT count(*) FROM results") == finished);
    CHECK(Count(s, "SELECT count(DISTINCT run_key) FROM samples") == finished);
    CHECK(std::get<std::string>(store::Select(s.db(), "PRAGMA integrity_check").rows.at(0).at(0)) == "ok");
    // With room again, a rerun finishes the sweep.
    const std::vector<SweepRun> runs = CheapRuns(n);
    const sched::SchedulerReport rep = sched::RunAll(s, runs, opt, nullptr);
    CHECK(rep.ok + rep.infeasible + rep.failed == n - finished);
    CHECK(Count(s, "SELECT count(*) FROM results") == n);
    CHECK(Count(s, "SELECT count(*) FROM runs WHERE status IN ('pending', 'running')") == 0);
  }
}
