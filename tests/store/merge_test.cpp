// Merge: shard databases into one.
#include "engine/store/merge.h"

#include <doctest/doctest.h>

#include <filesystem>

#include "engine/store/migrations.h"
#include "engine/store/queries.h"
#include "engine/store/results.h"
#include "tests/store/store_fixture.h"

using namespace jumpsweep;
using namespace jumpsweep::store;
using namespace jumpsweep::store_test;
namespace fs = std::filesystem;

TEST_CASE("merge: union, idempotent, conflicts and version mismatch refused") {
  TempDir dir;
  const std::string a = dir.File("a.db"), b = dir.File("b.db"), out = dir.File("out.db");
  const RunList runs = Runs({1000, 2000, 3000, 4000});
  {
    Store s = Store::Open(a);  // shard 1: runs 0, 1 of sweep "t"; run 1 also in "u"
    RunQueue(s).RegisterSweep("t", "T", "t.json", runs);
    RunQueue(s).RegisterSweep("u", "U", "u.json", {runs[1]});
    RunQueue(s).ClaimRuns({runs[0].first, runs[1].first}, 2, false, "n1", 1, 60);
    Results(s).Write(runs[0].first, MakeResult("ok", 0.1), "v", "c", "1/2");
    Results(s).Write(runs[1].first, MakeResult("failed", 0), "v", "c", "1/2");
    // A validation of run 0's result (as `validate` writes it): it goes with the result.
    s.db().Exec(
        "INSERT INTO validation (run_key, scenario, kind, dt_s, status, created_at) "
        "VALUES ('" +
        runs[0].first + "', 'dt/2', 'step', 0.0025, 'ok', 0)");
  }
  {
    Store s = Store::Open(b);  // shard 2: runs 2, 3; run 1 retried ok; run 0 identical
    RunQueue(s).RegisterSweep("t", "T", "t.json", runs);
    Results(s).Write(runs[0].first, MakeResult("ok", 0.1), "v", "c", "2/2");
    Results(s).Write(runs[1].first, MakeResult("ok", 0.2), "v", "c", "2/2");
    Results(s).Write(runs[2].first, MakeResult("infeasible", 0.3), "v", "c", "2/2");
    s.db().Exec(
        "INSERT INTO validation (run_key, scenario, kind, dt_s, status, created_at) "
        "VALUES ('" +
        runs[2].first + "', 'dt/4', 'step', 0.00125, 'ok', 0)");
    RunQueue(s).ClaimRun({runs[3].first}, false, "n2", 2, 60);  // killed while running
  }
  {
    Store s = Store::Open(out);  // OUT already knows run 2 as pending
    RunQueue(s).RegisterSweep("t", "T", "t.json", {runs[2]});
  }
  const MergeReport rep = Merge(out, {a, b});
  CHECK(rep.sweeps_added == 1);    // "u"
  CHECK(rep.memberships_added == 4);  // t: runs 0, 1, 3 (OUT had 2); u: run 1
  CHECK(rep.runs_copied == 4);     // a:0, a:1 (failed), b:1 (replaces failed), b:2
  CHECK(rep.runs_unchanged == 1);  // b:0 == a:0
  {
    Store s = Store::Open(out, true);
    CHECK(Queries(s).SweepNames() == std::vector<std::string>{"t", "u"});
    CHECK(Queries(s).SweepKeys("t").size() == 4);
    CHECK(RunQueue(s).Status(runs[0].first) == RunStatus::kOk);
    CHECK(RunQueue(s).Status(runs[1].first) == RunStatus::kOk);
    CHECK(RunQueue(s).Status(runs[2].first) == RunStatus::kInfeasible);
    CHECK(RunQueue(s).Status(runs[3].first) == RunStatus::kPending);
    CHECK(Results(s).Samples(runs[2].first).size() == 3);
    CHECK(Count(s, "SELECT count(*) FROM starts") == 6);
    // Validation rows travel with their results (run 0 from a, run 2 from b).
    CHECK(Count(s, "SELECT count(*) FROM validation") == 2);
    CHECK(Count(s, "SELECT count(*) FROM validation WHERE run_key = ? AND scenario = 'dt/2'",
                {runs[0].first}) == 1);
    CHECK(Select(s.db(), "PRAGMA integrity_check").rows[0][0] == Value(std::string("ok")));
    CHECK(Select(s.db(), "PRAGMA foreign_key_check").rows.empty());
  }
  const std::string merged = Dump(out);
  Merge(out, {a, b});
  CHECK(Dump(out) == merged);
  Merge(out, {b, a});
  CHECK(Dump(out) == merged);

  // A different result for a finished key: refused, OUT unchanged.
  const std::string c = dir.File("c.db");
  {
    Store s = Store::Open(c);
    RunQueue(s).RegisterSweep("v", "V", "v.json", {runs[0]});
    RunResult r = MakeResult("ok", 0.1);
    r.starts[0].final_cost += 1e-12;  // the run's own search differs
    Results(s).Write(runs[0].first, r, "v", "c", "");
  }
  try {
    Merge(out, {a, c});
    FAIL("merge should refuse the conflict");
  } catch (const MergeConflictError& e) {
    CHECK(e.keys() == std::vector<std::string>{runs[0].first});
    CHECK(std::string(e.what()).find(runs[0].first) != std::string::npos);
    CHECK(std::string(e.what()).find("merge refused") ==
          std::string::npos);  // the CLI says it once
  }
  CHECK(Dump(out) == merged);
  // A refused merge into a new OUT leaves no file behind.
  const std::string fresh = dir.File("fresh.db");
  CHECK_THROWS_AS(Merge(fresh, {a, c}), MergeConflictError);
  CHECK_FALSE(fs::exists(fresh));
  CHECK_FALSE(fs::exists(fresh + "-wal"));

  // The same own search with a better (cross-seeded) result: the better
  // copy wins, whichever side it is on; a worse copy changes nothing.
  const std::string better = dir.File("better.db"), worse = dir.File("worse.db");
  for (const auto& [path, height] : {std::pair{better, 0.5}, std::pair{worse, 0.05}}) {
    Store s = Store::Open(path);
    RunQueue(s).RegisterSweep("t", "T", "t.json", {runs[0]});
    RunResult r = MakeResult("ok", height);
    for (StartResult& st : r.starts) st.jump_height_m = 0.1;  // the same own search as a's
    r.summary.peak_torque_Nm[2] = 7.5;
    Results(s).Write(runs[0].first, r, "v", "c", "");
  }
  const MergeReport rep_worse = Merge(out, {worse});
  CHECK(rep_worse.runs_copied == 0);
  CHECK(Dump(out) == merged);
  Merge(out, {better});
  {
    Store s = Store::Open(out);
    CHECK(Select(s.db(), "SELECT performance_m FROM results WHERE run_key = ?", {runs[0].first})
              .rows[0][0] == Value(0.5));
  }
  const std::string with_better = Dump(out);
  Merge(out, {a, b});
  CHECK(Dump(out) == with_better);

  // An input of another schema version: refused, OUT unchanged.
  SetUserVersion(c, LatestSchemaVersion() + 1);
  CHECK(ErrorOf([&] { Merge(out, {a, c}); }).find("schema version") != std::string::npos);
  CHECK(Dump(out) == with_better);
  CHECK_THROWS_AS(Merge(out, {dir.File("missing.db")}), DbError);
  // A directory as input: a clear message, not "disk I/O error".
  CHECK(ErrorOf([&] { Merge(out, {dir.path.string()}); }).find("not a regular file") !=
        std::string::npos);
}

TEST_CASE("merge refuses a crafted key and leaves no new OUT") {
  TempDir dir;
  const std::string in = dir.File("in.db"), out = dir.File("out.db");
  const auto [key, spec] = Run(1000);
  {
    Store s = Store::Open(in);
    RunQueue(s).RegisterSweep("t", "T", "t.json", {{key, spec}});
    // A key that is a path, under a real spec (FOREIGN KEYs off: rows as a crafted shard has them).
    s.db().Exec("INSERT INTO runs (key, spec_json) VALUES ('../../../../" + key.substr(12) +
                "', '" + spec + "')");
  }
  const std::string why = ErrorOf([&] { Merge(out, {in}); });
  CHECK(why.find("run '../../../../") != std::string::npos);
  CHECK(why.find("lowercase hex") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  CHECK_FALSE(fs::exists(out + "-wal"));
}
