// Results: writing finished runs and reading their samples back.
#include "engine/store/results.h"

#include <doctest/doctest.h>

#include <cmath>

#include "tests/store/store_fixture.h"

using namespace jumpsweep;
using namespace jumpsweep::store;
using namespace jumpsweep::store_test;

TEST_CASE("WriteResult stores everything in one transaction, idempotently") {
  TempDir dir;
  Store s = Store::Open(dir.File("w.db"));
  const RunList runs = Runs({1000, 2000, 3000});
  RunQueue(s).RegisterSweep("w", "", "", runs);
  const std::string k0 = runs[0].first, k1 = runs[1].first, k2 = runs[2].first;

  const RunResult r = MakeResult("ok", 0.3);
  Results(s).Write(k0, r, "0.1.0", "abc123", "1/4");
  Results(s).Write(k0, r, "0.1.0", "abc123", "1/4");  // replaces, does not duplicate
  CHECK(RowsOf(s, "results", k0) == 1);
  CHECK(RowsOf(s, "starts", k0) == 2);
  CHECK(RowsOf(s, "samples", k0) == 3);
  Table run = Select(
      s.db(),
      "SELECT status, error, wall_time_s, engine_version, git_commit, shard, lease_expires_at "
      "FROM runs WHERE key = ?",
      {k0});
  CHECK(run.rows[0] == std::vector<Value>{std::string("ok"), nullptr, 1.5, std::string("0.1.0"),
                                          std::string("abc123"), std::string("1/4"), nullptr});
  const auto samples = Results(s).Samples(k0);
  REQUIRE(samples.size() == 3);
  CHECK(samples[1][5] == r.samples[1][5]);
  CHECK(std::isnan(samples[2][13]));
  Table res = Select(s.db(),
                     "SELECT jump_height_m, spring_engaged, best_start, free_points_json, "
                     "violations_json FROM results WHERE run_key = ?",
                     {k0});
  CHECK(res.rows[0] == std::vector<Value>{0.3, int64_t{1}, int64_t{1}, std::string("[0.1,0.2,0.3]"),
                                          std::string("[\"one\",\"two\"]")});

  // Failed runs keep their starts but have no results row.
  Results(s).Write(k1, MakeResult("failed", 0), "0.1.0", "abc123", "");
  CHECK(RowsOf(s, "results", k1) == 0);
  CHECK(RowsOf(s, "starts", k1) == 2);

  // A failure mid-write (bad sample row after results and starts) leaves
  // no partial rows, and keeps an earlier result intact.
  RunResult bad = MakeResult("ok", 0.5);
  bad.samples[1].pop_back();
  CHECK_THROWS_AS(Results(s).Write(k2, bad, "v", "c", ""), DbError);
  CHECK(RowsOf(s, "results", k2) + RowsOf(s, "starts", k2) + RowsOf(s, "samples", k2) == 0);
  CHECK(RunQueue(s).Status(k2) == RunStatus::kPending);
  CHECK_THROWS_AS(Results(s).Write(k0, bad, "v", "c", ""), DbError);
  CHECK(Count(s, "SELECT count(*) FROM results WHERE run_key = ? AND jump_height_m = 0.3", {k0}) ==
        1);
  CHECK(RowsOf(s, "samples", k0) == 3);

  // The batch is all or nothing.
  std::vector<FinishedRun> batch = {{k2, MakeResult("infeasible", 0.1), "v", "c", ""},
                                    {k1, bad, "v", "c", ""}};
  CHECK_THROWS_AS(Results(s).WriteBatch(batch), DbError);
  CHECK(RunQueue(s).Status(k2) == RunStatus::kPending);
  batch[1].result = MakeResult("ok", 0.4);
  Results(s).WriteBatch(batch);
  CHECK(RunQueue(s).Status(k2) == RunStatus::kInfeasible);
  CHECK(RunQueue(s).Status(k1) == RunStatus::kOk);
  CHECK(RowsOf(s, "results", k2) == 1);

  CHECK_THROWS_AS(Results(s).Write("nokey", r, "v", "c", ""), DbError);
  RunResult pending = r;
  pending.status = RunStatus::kPending;
  CHECK_THROWS_AS(Results(s).Write(k0, pending, "v", "c", ""), DbError);

  CHECK(Select(s.db(), "PRAGMA integrity_check").rows[0][0] == Value(std::string("ok")));
  CHECK(Select(s.db(), "PRAGMA foreign_key_check").rows.empty());
}
