// The SQLite results store, on real database files in a temporary directory.
#include "engine/store/store.h"

#include <doctest/doctest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <thread>

#include "engine/sim/timeseries.h"
#include "engine/spec/run_key_hash.h"
#include "engine/spec/run_spec.h"
#include "engine/store/merge.h"
#include "engine/store/migrations.h"
#include "engine/store/process.h"
#include "engine/store/read_only_sql.h"
#include "engine/store/stored_input.h"
#include "tests/temp_dir.h"

using namespace jumpsweep;
using namespace jumpsweep::store;
namespace fs = std::filesystem;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

struct TempDir : jumpsweep::testing::TempDir {
  TempDir() : jumpsweep::testing::TempDir("store_test") {}
};

// (key, canonical spec) of a real RunSpec with stiffness k (N/m).
std::pair<std::string, std::string> Run(double k, const std::string& robot = "biarticular") {
  const RunSpec spec = ResolveRunSpec({{"spring.stiffness", k}, {"robot", robot}});
  return {RunKey(spec), CanonicalJson(spec).dump()};
}

RunList Runs(std::initializer_list<double> ks) {
  RunList out;
  for (double k : ks) out.push_back(Run(k));
  return out;
}

// A hand-made result: two starts, three sample rows (the last without step quantities).
RunResult MakeResult(const std::string& status, double height) {
  RunResult r;
  r.status = ParseRunStatus(status).value();
  r.error = status == "ok" ? "" : "trunk angle 12 deg > 10 deg";
  r.best_start = 1;
  r.summary.jump_height_m = height;
  r.summary.performance = height;
  r.summary.takeoff_time_s = 0.21;
  r.summary.peak_torque_Nm = {19.5, 18.25, 7.0};
  r.summary.peak_velocity_radps = {12.0, 15.5, 9.0};
  r.summary.spring_engaged = true;
  r.summary.engage_time_s = 0.05;
  r.summary.rest_length_m = 0.31;
  r.summary.feasibility.violations = {"one", "two"};
  r.objective = 0.125;
  r.free_points = {0.1, 0.2, 0.3};
  for (int i = 0; i < 2; ++i) {
    StartResult s;
    s.index = i;
    s.guess = i ? "perturbed:linear" : "linear";
    s.status = ParseRunStatus(status).value();
    s.final_cost = 0.1 * (i + 1);
    s.jump_height_m = height;
    s.feasible = status == "ok";
    s.iterations = 10 + i;
    s.termination = "CONVERGENCE";
    s.free_points = {1, 2, 3};
    r.starts.push_back(s);
  }
  const size_t width = TimeSeriesColumns().size();
  for (int k = 0; k < 3; ++k) {
    std::vector<double> row(width);
    for (size_t c = 0; c < width; ++c) row[c] = k * 100.0 + c + height;
    if (k == 2) row[13] = row[14] = kNaN;  // tau: no step after t_f
    r.samples.push_back(row);
  }
  r.wall_time_s = 1.5;
  return r;
}

int64_t Count(Store& s, const std::string& sql, const std::vector<Value>& params = {}) {
  return std::get<int64_t>(Select(s.db(), sql, params).rows.at(0).at(0));
}

int64_t RowsOf(Store& s, const std::string& table, const std::string& key) {
  return Count(s, "SELECT count(*) FROM " + table + " WHERE run_key = ?", {key});
}

// Every row of every table, as text, for "unchanged" checks.
std::string Dump(const std::string& path) {
  Store s = Store::Open(path, true);
  std::string out;
  for (const char* t : {"sweeps", "sweep_runs", "runs", "results", "starts", "samples"}) {
    Table tab = Select(s.db(), std::string("SELECT * FROM ") + t + " ORDER BY 1, 2");
    out += std::string("#") + t + "\n";
    for (const auto& row : tab.rows) {
      for (const Value& v : row) out += ValueToString(v) + "|";
      out += "\n";
    }
  }
  return out;
}

void SetUserVersion(const std::string& path, int v) {
  Database db(path, false);
  db.Exec("PRAGMA user_version = " + std::to_string(v));
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> Names(const Table& t, size_t col = 0) {
  std::vector<std::string> out;
  for (const auto& row : t.rows) out.push_back(ValueToString(row.at(col)));
  return out;
}

}  // namespace

TEST_CASE("migrations create the schema and track user_version") {
  TempDir dir;
  const std::string path = dir.File("a.db");
  {
    Store s = Store::Open(path);
    CHECK(SchemaVersion(s.db()) == LatestSchemaVersion());
    CHECK(LatestSchemaVersion() >= 1);
    CHECK(Select(s.db(), "PRAGMA journal_mode").rows[0][0] == Value(std::string("wal")));
    CHECK(Select(s.db(), "PRAGMA foreign_keys").rows[0][0] == Value(int64_t{1}));
    // The results and samples columns are the names the engine produces.
    std::vector<std::string> expect = {"run_key"};
    for (const auto& [name, v] : ResultScalars(RunResult{})) expect.push_back(name);
    expect.push_back("free_points_json");
    expect.push_back("violations_json");
    for (const char* c : {"min_clearance_point", "flights_json", "best_origin", "design_json",
                          "worst_scenario", "touchdowns_json", "ladder_json"}) {
      expect.push_back(c);
    }
    // Later migrations append columns: compare as sets.
    auto have = Names(Select(s.db(), "SELECT name FROM pragma_table_info('results')"));
    std::sort(have.begin(), have.end());
    std::sort(expect.begin(), expect.end());
    CHECK(have == expect);
    expect = {"run_key", "k"};
    for (const auto& c : TimeSeriesColumns()) expect.push_back(c);
    CHECK(Names(Select(s.db(), "SELECT name FROM pragma_table_info('samples')")) == expect);
  }
  Store again = Store::Open(path);  // already current: nothing to do
  CHECK(SchemaVersion(again.db()) == LatestSchemaVersion());
  CHECK(Select(Store::Open(path, true).db(), "PRAGMA integrity_check").rows[0][0] ==
        Value(std::string("ok")));
}

TEST_CASE("a database newer than the binary is refused") {
  TempDir dir;
  const std::string path = dir.File("new.db");
  Store::Open(path);
  SetUserVersion(path, LatestSchemaVersion() + 1);
  const std::string expect = "database schema version " +
                             std::to_string(LatestSchemaVersion() + 1) +
                             " is newer than this jumpsweep (knows up to " +
                             std::to_string(LatestSchemaVersion()) + "); upgrade jumpsweep";
  CHECK(ErrorOf([&] { Store::Open(path); }) == expect);
  CHECK(ErrorOf([&] { Store::Open(path, true); }) == expect);
  CHECK(ErrorOf([&] { ReadOnlySql(path, "SELECT 1"); }) == expect);
  CHECK_THROWS_AS(Store::Open(path), DbInputError);
  // In rollback-journal mode it stays so: refused before the switch to WAL.
  {
    Database db(path, false);
    db.Exec("PRAGMA journal_mode = DELETE");
  }
  CHECK(ErrorOf([&] { Store::Open(path); }) == expect);
  CHECK(!fs::exists(path + "-wal"));
  {
    Database db(path, true);
    Statement mode(db, "PRAGMA journal_mode");
    REQUIRE(mode.Step());
    CHECK(mode.ColumnText(0) == "delete");
  }
  CHECK_THROWS_AS(Store::Open(dir.File("missing.db"), true), DbError);
  CHECK(!fs::exists(dir.File("missing.db")));
}

TEST_CASE("RegisterSweep is idempotent, shares runs, never touches existing ones") {
  TempDir dir;
  Store s = Store::Open(dir.File("r.db"));
  const RunList a = Runs({5000, 10000, 15000});
  const RunList b = {a[1], Run(20000)};
  s.RegisterSweep("a", "Sweep A", "sweeps/a.json", a);
  s.RegisterSweep("a", "Sweep A", "sweeps/a.json", a);
  s.RegisterSweep("b", "Sweep B", "sweeps/b.json", b);
  CHECK(Count(s, "SELECT count(*) FROM runs") == 4);
  CHECK(Count(s, "SELECT count(*) FROM sweep_runs") == 5);
  CHECK(Count(s, "SELECT count(*) FROM sweeps") == 2);
  CHECK(s.SweepKeys("a") == std::vector<std::string>{a[0].first, a[1].first, a[2].first});
  CHECK(s.SweepKeys("b") == std::vector<std::string>{a[1].first, b[1].first});
  CHECK_THROWS_AS(s.SweepKeys("nope"), QueryError);

  REQUIRE(s.ClaimRun({a[1].first}, false, "h", 1, 60) == a[1].first);
  s.WriteResult(a[1].first, MakeResult("ok", 0.3), "0.1.0", "abc", "");
  s.RegisterSweep("a", "Sweep A v2", "sweeps/a.json", a);
  CHECK(s.Status(a[1].first) == RunStatus::kOk);
  CHECK(s.Statuses({a[0].first, a[1].first, "missing"}) ==
        std::map<std::string, RunStatus>{{a[0].first, RunStatus::kPending}, {a[1].first, RunStatus::kOk}});
  CHECK(s.SpecJson(a[0].first) == a[0].second);
  CHECK(s.ResolveKey(a[0].first.substr(0, 10)) == a[0].first);
  CHECK_THROWS_AS(s.ResolveKey("zz"), QueryError);
  CHECK(std::get<std::string>(Select(s.db(), "SELECT title FROM sweeps WHERE name = 'a'").rows[0][0]) ==
        "Sweep A v2");

  const auto summary = s.Summary();
  REQUIRE(summary.size() == 2);
  CHECK(summary[0].name == "a");
  CHECK(summary[0].total == 3);
  CHECK(summary[0].counts.at("ok") == 1);
  CHECK(summary[0].counts.at("pending") == 2);
  CHECK(summary[0].wall_time_s == 1.5);
  REQUIRE(summary[0].workers.size() == 1);
  CHECK(summary[0].workers[0].host == "h");
  CHECK(summary[0].workers[0].finished == 1);
  CHECK_THROWS_AS(s.Summary("nope"), QueryError);
}

TEST_CASE("claims, leases, reclaim after expiry, release") {
  TempDir dir;
  Store s = Store::Open(dir.File("c.db"));
  const RunList runs = Runs({1000, 2000, 3000});
  s.RegisterSweep("c", "", "", runs);
  const std::vector<std::string> keys = {runs[0].first, runs[1].first, runs[2].first};

  CHECK(s.ClaimRun(keys, false, "h1", 11, 60) == keys[0]);
  CHECK(s.ClaimRun(keys, false, "h2", 22, 60) == keys[1]);  // keys[0] is leased
  Table row = Select(s.db(), "SELECT status, host, pid, attempts FROM runs WHERE key = ?", {keys[0]});
  CHECK(row.rows[0] ==
        std::vector<Value>{std::string("running"), std::string("h1"), int64_t{11}, int64_t{1}});
  CHECK(s.RenewLeases({keys[0], keys[1]}, "h1", 11, 60) == 1);  // only its own

  // A worker that stops renewing loses its runs to the next claimer: its
  // 50 ms lease expires on the store's clock, 150 ms on.
  double now = NowUnix();
  s.SetClock([&now] { return now; });
  CHECK(s.ClaimRun({keys[2]}, false, "h1", 11, 0.05) == keys[2]);
  CHECK(!s.ClaimRun({keys[2]}, false, "h2", 22, 60));
  now += 0.04;
  CHECK(!s.ClaimRun({keys[2]}, false, "h2", 22, 60));  // not yet
  now += 0.11;
  CHECK(s.Summary("c")[0].stale_running == 1);
  CHECK(s.ClaimRun({keys[2]}, false, "h2", 22, 60) == keys[2]);
  CHECK(Count(s, "SELECT attempts FROM runs WHERE key = ?", {keys[2]}) == 2);
  CHECK(s.RenewLeases({keys[2]}, "h1", 11, 60) == 0);  // lost

  s.ReleaseRuns(keys);
  CHECK(Count(s, "SELECT count(*) FROM runs WHERE status = 'pending'") == 3);
  CHECK(s.ClaimRuns(keys, 2, false, "h", 1, 60) == std::vector<std::string>{keys[0], keys[1]});
  CHECK(s.ClaimRuns(keys, 5, false, "h", 1, 60) == std::vector<std::string>{keys[2]});
  CHECK(s.ClaimRuns(keys, 5, false, "h", 1, 60).empty());

  // Failed runs only with retry_failed; finished runs are never released.
  s.WriteResult(keys[0], MakeResult("failed", 0), "v", "c", "");
  s.WriteResult(keys[1], MakeResult("ok", 0.2), "v", "c", "");
  s.ReleaseRuns(keys);
  CHECK(s.Status(keys[0]) == RunStatus::kFailed);
  CHECK(s.Status(keys[1]) == RunStatus::kOk);
  CHECK(s.ClaimRun(keys, false, "h", 1, 60) == keys[2]);
  CHECK(!s.ClaimRun(keys, false, "h", 1, 60));
  CHECK(s.ClaimRun(keys, true, "h", 1, 60) == keys[0]);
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
  s.RegisterSweep("l", "", "", runs);
  const std::string a = runs[0].first, b = runs[1].first;
  REQUIRE(s.ClaimRun({a}, false, "here", child, 600) == a);
  REQUIRE(s.ClaimRun({b}, false, "there", child, 600) == b);
  CHECK(Count(s, "SELECT count(*) FROM runs WHERE pid_start = ?", {child_id}) == 2);
  CHECK(!s.ClaimRun({a, b}, false, "here", me, 60));  // its holder is alive
  CHECK(s.Summary("l", "here")[0].dead_local_running == 0);
  kill(child, SIGKILL);
  for (int i = 0; i < 200 && ProcessIdentity(child) == child_id; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  CHECK(ProcessIdentity(child).empty());  // a zombie has no identity
  CHECK(LocalProcessGone(child, child_id));
  const SweepStatus st = s.Summary("l", "here")[0];
  CHECK(st.dead_local_running == 1);
  CHECK(st.dead_local_pids == std::vector<int64_t>{child});
  CHECK(s.Summary("l")[0].dead_local_running == 0);  // no local host given: not judged
  waitpid(child, nullptr, 0);
  CHECK(LocalProcessGone(child, child_id));
  // Reclaimed at once by a claimer of the same host; the other host's lease
  // is not judged here and waits for its expiry.
  CHECK(s.ClaimRuns({a, b}, 2, false, "here", me, 60) == std::vector<std::string>{a});
  CHECK(Count(s, "SELECT attempts FROM runs WHERE key = ?", {a}) == 2);
  CHECK(Count(s, "SELECT count(*) FROM runs WHERE key = ? AND pid_start = ?", {a, mine}) == 1);
  const std::vector<Lease> left = s.UnfinishedRuns({a, b}, "here");
  REQUIRE(left.size() == 2);
  CHECK(left[1].host == "there");
  CHECK(!left[1].holder_gone);
  // The cross-seeding claim likewise.
  CHECK(s.ClaimCrossSeed("l", "there", child, 600));
  CHECK(!s.ClaimCrossSeed("l", "here", me, 600));  // another host's lease: waits
  s.ReleaseCrossSeed("l", "there", child);
  CHECK(s.ClaimCrossSeed("l", "here", child, 600));  // held by a process of this host...
  CHECK(s.ClaimCrossSeed("l", "here", me, 600));     // ... that is gone: reclaimed at once
}

TEST_CASE("WriteResult stores everything in one transaction, idempotently") {
  TempDir dir;
  Store s = Store::Open(dir.File("w.db"));
  const RunList runs = Runs({1000, 2000, 3000});
  s.RegisterSweep("w", "", "", runs);
  const std::string k0 = runs[0].first, k1 = runs[1].first, k2 = runs[2].first;

  const RunResult r = MakeResult("ok", 0.3);
  s.WriteResult(k0, r, "0.1.0", "abc123", "1/4");
  s.WriteResult(k0, r, "0.1.0", "abc123", "1/4");  // replaces, does not duplicate
  CHECK(RowsOf(s, "results", k0) == 1);
  CHECK(RowsOf(s, "starts", k0) == 2);
  CHECK(RowsOf(s, "samples", k0) == 3);
  Table run = Select(s.db(), "SELECT status, error, wall_time_s, engine_version, git_commit, shard, lease_expires_at "
      "FROM runs WHERE key = ?",
      {k0});
  CHECK(run.rows[0] == std::vector<Value>{std::string("ok"), nullptr, 1.5, std::string("0.1.0"),
                                          std::string("abc123"), std::string("1/4"), nullptr});
  const auto samples = s.Samples(k0);
  REQUIRE(samples.size() == 3);
  CHECK(samples[1][5] == r.samples[1][5]);
  CHECK(std::isnan(samples[2][13]));
  Table res = Select(s.db(), "SELECT jump_height_m, spring_engaged, best_start, free_points_json, "
      "violations_json FROM results WHERE run_key = ?",
      {k0});
  CHECK(res.rows[0] == std::vector<Value>{0.3, int64_t{1}, int64_t{1}, std::string("[0.1,0.2,0.3]"),
                                          std::string("[\"one\",\"two\"]")});

  // Failed runs keep their starts but have no results row.
  s.WriteResult(k1, MakeResult("failed", 0), "0.1.0", "abc123", "");
  CHECK(RowsOf(s, "results", k1) == 0);
  CHECK(RowsOf(s, "starts", k1) == 2);

  // A failure mid-write (bad sample row after results and starts) leaves
  // no partial rows, and keeps an earlier result intact.
  RunResult bad = MakeResult("ok", 0.5);
  bad.samples[1].pop_back();
  CHECK_THROWS_AS(s.WriteResult(k2, bad, "v", "c", ""), DbError);
  CHECK(RowsOf(s, "results", k2) + RowsOf(s, "starts", k2) + RowsOf(s, "samples", k2) == 0);
  CHECK(s.Status(k2) == RunStatus::kPending);
  CHECK_THROWS_AS(s.WriteResult(k0, bad, "v", "c", ""), DbError);
  CHECK(Count(s, "SELECT count(*) FROM results WHERE run_key = ? AND jump_height_m = 0.3", {k0}) ==
        1);
  CHECK(RowsOf(s, "samples", k0) == 3);

  // The batch is all or nothing.
  std::vector<FinishedRun> batch = {{k2, MakeResult("infeasible", 0.1), "v", "c", ""},
                                    {k1, bad, "v", "c", ""}};
  CHECK_THROWS_AS(s.WriteResults(batch), DbError);
  CHECK(s.Status(k2) == RunStatus::kPending);
  batch[1].result = MakeResult("ok", 0.4);
  s.WriteResults(batch);
  CHECK(s.Status(k2) == RunStatus::kInfeasible);
  CHECK(s.Status(k1) == RunStatus::kOk);
  CHECK(RowsOf(s, "results", k2) == 1);

  CHECK_THROWS_AS(s.WriteResult("nokey", r, "v", "c", ""), DbError);
  RunResult pending = r;
  pending.status = RunStatus::kPending;
  CHECK_THROWS_AS(s.WriteResult(k0, pending, "v", "c", ""), DbError);

  CHECK(Select(s.db(), "PRAGMA integrity_check").rows[0][0] == Value(std::string("ok")));
  CHECK(Select(s.db(), "PRAGMA foreign_key_check").rows.empty());
}

TEST_CASE("query: filters, columns, run keys, injection attempts") {
  TempDir dir;
  Store s = Store::Open(dir.File("q.db"));
  const RunList runs = {Run(5000), Run(10000), Run(15000, "monoarticular")};
  s.RegisterSweep("q", "", "", runs);
  s.RegisterSweep("other", "", "", {Run(99000)});
  s.WriteResult(runs[0].first, MakeResult("ok", 0.30), "v", "c", "");
  s.WriteResult(runs[1].first, MakeResult("ok", 0.40), "v", "c", "");

  Table t = s.Query("q", {"robot=biarticular", "jump_height_m >= 0.35"},
                    {"key", "stiffness", "jump_height_m"});
  CHECK(t.header == std::vector<std::string>{"key", "stiffness", "jump_height_m"});
  REQUIRE(t.rows.size() == 1);
  CHECK(t.rows[0][0] == Value(runs[1].first));
  CHECK(ValueToString(t.rows[0][1]) == "10000");

  CHECK(s.Query("q", {}).rows.size() == 3);  // all runs, results left-joined
  CHECK(s.Query("", {}).rows.size() == 4);
  CHECK(s.Query("q", {"status != ok"}).rows.size() == 1);
  CHECK(s.Query("q", {"robot~mono%"}).rows.size() == 1);
  CHECK(s.Query("q", {"spring.stiffness<12000"}).rows.size() == 2);
  CHECK(s.Query("q", {"activation_angle_deg=-90"}).rows.size() == 3);
  CHECK(s.Query("q", {"robot='biarticular'"}).rows.size() == 2);
  CHECK(Names(s.Query("q", {}, {"stiffness"}, "-stiffness")) ==
        std::vector<std::string>{"15000", "10000", "5000"});
  CHECK(s.Query("q", {}, {"key"}, "", 1).rows.size() == 1);
  CHECK(s.Query("q", {}, {"spring.r_knee"}).rows[0][0] == Value(0.03));

  // Values are bound, never spliced: a quote trick matches nothing.
  CHECK(s.Query("q", {"robot=biarticular' OR '1'='1"}).rows.empty());
  CHECK(s.Query("q", {"robot=x\" OR \"1\"=\"1"}).rows.empty());
  // Column names come from an allowlist.
  CHECK_THROWS_AS(s.Query("q", {}, {"robot;DROP TABLE runs"}), QueryError);
  CHECK_THROWS_AS(s.Query("q", {"robot;DROP TABLE runs=1"}), QueryError);
  CHECK(ErrorOf([&] { s.Query("q", {"nosuch=1"}); }).find("unknown column 'nosuch'") !=
        std::string::npos);
  CHECK_THROWS_AS(s.Query("q", {"robot"}), QueryError);
  CHECK_THROWS_AS(s.Query("q", {"=3"}), QueryError);
  CHECK_THROWS_AS(s.Query("q", {}, {"key"}, "1; DROP TABLE runs"), QueryError);
  CHECK_THROWS_AS(s.Query("nosweep", {}), QueryError);
  // A LIKE pattern over SQLite's limit (50000 bytes) is bad input, not a
  // database error (found by tests/fuzz/query_fuzz.cpp).
  CHECK(s.Query("q", {"robot~" + std::string(50000, '%')}).rows.size() == 3);
  CHECK_THROWS_AS(s.Query("q", {"robot~" + std::string(50001, 'a')}), QueryError);
  CHECK(ErrorOf([&] { s.Query("q", {"robot~" + std::string(50001, 'a')}); })
            .find("more than SQLite's limit of 50000") != std::string::npos);
  CHECK(Count(s, "SELECT count(*) FROM runs") == 4);

  // The allowlist is v_results' columns plus key.
  const auto cols = s.QueryColumns();
  CHECK(std::find(cols.begin(), cols.end(), "jump_height_m") != cols.end());
  CHECK(std::find(cols.begin(), cols.end(), "stiffness") != cols.end());
  // The documented view query works.
  CHECK(Select(s.db(), "SELECT robot, stiffness, activation_angle_deg, jump_height_m FROM v_results")
            .rows.size() == 2);
}

TEST_CASE("ReadOnlySql allows one SELECT and refuses everything else") {
  TempDir dir;
  const std::string path = dir.File("sql.db");
  {
    Store s = Store::Open(path);
    s.RegisterSweep("x", "", "", Runs({1000, 2000}));
  }
  const std::string before = Dump(path);
  Table t = ReadOnlySql(path, "SELECT robot, stiffness FROM v_runs ORDER BY stiffness;");
  CHECK(t.header == std::vector<std::string>{"robot", "stiffness"});
  CHECK(t.rows.size() == 2);
  CHECK(ReadOnlySql(path, "  SELECT count(*) FROM runs ; -- done\n").rows[0][0] ==
        Value(int64_t{2}));
  CHECK(ReadOnlySql(path,
                           "WITH RECURSIVE n(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM n "
                           "WHERE i < 5) SELECT sum(i) FROM n")
            .rows[0][0] == Value(int64_t{15}));
  CHECK(ReadOnlySql(path, "SELECT name FROM pragma_table_info('runs')").rows.size() > 5);
  CHECK(ReadOnlySql(path, "SELECT value FROM json_each('[1,2,3]')").rows.size() == 3);
  CHECK(ReadOnlySql(path, "PRAGMA table_info(results)").rows.size() > 20);
  CHECK(ReadOnlySql(path, "PRAGMA user_version").rows[0][0] ==
        Value(int64_t{LatestSchemaVersion()}));

  for (const std::string& sql :
       std::vector<std::string>{"INSERT INTO sweeps VALUES ('y', '', '', 0)",
                                "DELETE FROM runs",
                                "DROP TABLE runs",
                                "UPDATE runs SET status = 'failed'",
                                "CREATE TABLE t (x)",
                                "CREATE TEMP TABLE t (x)",
                                "ATTACH DATABASE '" + dir.File("other.db") + "' AS o",
                                "PRAGMA user_version = 9",
                                "PRAGMA journal_mode = DELETE",
                                "PRAGMA writable_schema = ON",
                                "PRAGMA wal_checkpoint",
                                "VACUUM",
                                "UPDATE sqlite_master SET sql = 'x'",
                                "SELECT writefile('x', 'y')",
                                "BEGIN",
                                "SELECT 1; DROP TABLE runs",
                                "SELECT 1; SELECT 2",
                                "WITH x AS (SELECT 1) DELETE FROM runs",
                                "",
                                "   -- nothing",
                                "SELECT * FROM nosuch"}) {
    CAPTURE(sql);
    CHECK_THROWS_AS(ReadOnlySql(path, sql), QueryError);
  }
  CHECK(ErrorOf([&] { ReadOnlySql(path, "DELETE FROM runs"); }).find("read-only") !=
        std::string::npos);
  CHECK(ErrorOf([&] {
          ReadOnlySql(path, "SELECT 1; SELECT 2");
        }).find("exactly one statement") != std::string::npos);
  CHECK(!fs::exists(dir.File("other.db")));
  CHECK(Dump(path) == before);
  CHECK(SchemaVersion(Store::Open(path, true).db()) == LatestSchemaVersion());
}

TEST_CASE(
    "ReadOnlySql stops a statement at its limits: time, rows, bytes, a value, SQLite's heap") {
  TempDir dir;
  const std::string path = dir.File("l.db");
  Store::Open(path).RegisterSweep("s", "", "", Runs({1000}));
  const std::string forever = "WITH RECURSIVE c(x) AS (SELECT 1 UNION ALL SELECT x + 1 FROM c) ";
  SqlLimits small;
  small.timeout_s = 0.3;
  small.max_rows = 1000;
  small.max_bytes = 1 << 20;
  const sqlite3_int64 heap_before = sqlite3_hard_heap_limit64(-1);
  auto error = [&](const std::string& sql) {
    try {
      ReadOnlySql(path, sql, small);
    } catch (const QueryError& e) {
      return std::string(e.what());
    }
    return std::string("(no QueryError)");
  };
  const auto t0 = std::chrono::steady_clock::now();
  CHECK(error(forever + "SELECT count(*) FROM c").find("time limit of 0.3 s (--timeout)") !=
        std::string::npos);
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(waited >= 0.3);
  CHECK(waited < 3);
  CHECK(error(forever + "SELECT x FROM c").find("more than 1000 rows (--max-rows)") !=
        std::string::npos);
  CHECK(error(forever + "SELECT randomblob(100000) FROM c")
            .find("larger than 1048576 bytes (--max-bytes)") != std::string::npos);
  CHECK(error("SELECT zeroblob(2000000)").find("a value may be at most 1048576 bytes") !=
        std::string::npos);
  const std::string many =
      "WITH RECURSIVE c(x) AS (SELECT 1 UNION ALL SELECT x + 1 FROM c LIMIT 250000) ";
  small.timeout_s = 60;
  // A function's result (not only a literal blob) is held to the limit too.
  CHECK(error("SELECT replace(hex(zeroblob(300000)), '0', 'ab')")
            .find("a value may be at most 1048576 bytes") != std::string::npos);
  // 100 MB of distinct values need more than SQLite's 65 MiB here (its
  // temporary tables stay in that heap: no temporary files).
  CHECK(error(many + "SELECT count(DISTINCT randomblob(400)) FROM c")
            .find("more memory than jumpsweep sql allows SQLite (65 MiB") != std::string::npos);
  CHECK(sqlite3_hard_heap_limit64(-1) == heap_before);  // restored
  // Within the limits, as usual.
  CHECK(ReadOnlySql(path, many + "SELECT count(*) FROM c", small).rows[0][0] ==
        Value(int64_t{250000}));
}

TEST_CASE("merge: union, idempotent, conflicts and version mismatch refused") {
  TempDir dir;
  const std::string a = dir.File("a.db"), b = dir.File("b.db"), out = dir.File("out.db");
  const RunList runs = Runs({1000, 2000, 3000, 4000});
  {
    Store s = Store::Open(a);  // shard 1: runs 0, 1 of sweep "t"; run 1 also in "u"
    s.RegisterSweep("t", "T", "t.json", runs);
    s.RegisterSweep("u", "U", "u.json", {runs[1]});
    s.ClaimRuns({runs[0].first, runs[1].first}, 2, false, "n1", 1, 60);
    s.WriteResult(runs[0].first, MakeResult("ok", 0.1), "v", "c", "1/2");
    s.WriteResult(runs[1].first, MakeResult("failed", 0), "v", "c", "1/2");
    // A validation of run 0's result (as `validate` writes it): it goes with the result.
    s.db().Exec("INSERT INTO validation (run_key, scenario, kind, dt_s, status, created_at) "
                "VALUES ('" + runs[0].first + "', 'dt/2', 'step', 0.0025, 'ok', 0)");
  }
  {
    Store s = Store::Open(b);  // shard 2: runs 2, 3; run 1 retried ok; run 0 identical
    s.RegisterSweep("t", "T", "t.json", runs);
    s.WriteResult(runs[0].first, MakeResult("ok", 0.1), "v", "c", "2/2");
    s.WriteResult(runs[1].first, MakeResult("ok", 0.2), "v", "c", "2/2");
    s.WriteResult(runs[2].first, MakeResult("infeasible", 0.3), "v", "c", "2/2");
    s.db().Exec("INSERT INTO validation (run_key, scenario, kind, dt_s, status, created_at) "
                "VALUES ('" + runs[2].first + "', 'dt/4', 'step', 0.00125, 'ok', 0)");
    s.ClaimRun({runs[3].first}, false, "n2", 2, 60);  // killed while running
  }
  {
    Store s = Store::Open(out);  // OUT already knows run 2 as pending
    s.RegisterSweep("t", "T", "t.json", {runs[2]});
  }
  const MergeReport rep = Merge(out, {a, b});
  CHECK(rep.sweeps_added == 1);    // "u"
  CHECK(rep.runs_copied == 4);     // a:0, a:1 (failed), b:1 (replaces failed), b:2
  CHECK(rep.runs_unchanged == 1);  // b:0 == a:0
  {
    Store s = Store::Open(out, true);
    CHECK(s.SweepNames() == std::vector<std::string>{"t", "u"});
    CHECK(s.SweepKeys("t").size() == 4);
    CHECK(s.Status(runs[0].first) == RunStatus::kOk);
    CHECK(s.Status(runs[1].first) == RunStatus::kOk);
    CHECK(s.Status(runs[2].first) == RunStatus::kInfeasible);
    CHECK(s.Status(runs[3].first) == RunStatus::kPending);
    CHECK(s.Samples(runs[2].first).size() == 3);
    CHECK(Count(s, "SELECT count(*) FROM starts") == 6);
    // Validation rows travel with their results (run 0 from a, run 2 from b).
    CHECK(Count(s, "SELECT count(*) FROM validation") == 2);
    CHECK(Count(s, "SELECT count(*) FROM validation WHERE run_key = ? AND scenario = 'dt/2'", {runs[0].first}) == 1);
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
    s.RegisterSweep("v", "V", "v.json", {runs[0]});
    RunResult r = MakeResult("ok", 0.1);
    r.starts[0].final_cost += 1e-12;  // the run's own search differs
    s.WriteResult(runs[0].first, r, "v", "c", "");
  }
  try {
    Merge(out, {a, c});
    FAIL("merge should refuse the conflict");
  } catch (const MergeConflictError& e) {
    CHECK(e.keys() == std::vector<std::string>{runs[0].first});
    CHECK(std::string(e.what()).find(runs[0].first) != std::string::npos);
    CHECK(std::string(e.what()).find("merge refused") == std::string::npos);  // the CLI says it once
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
    s.RegisterSweep("t", "T", "t.json", {runs[0]});
    RunResult r = MakeResult("ok", height);
    for (StartResult& st : r.starts) st.jump_height_m = 0.1;  // the same own search as a's
    r.summary.peak_torque_Nm[2] = 7.5;
    s.WriteResult(runs[0].first, r, "v", "c", "");
  }
  const MergeReport rep_worse = Merge(out, {worse});
  CHECK(rep_worse.runs_copied == 0);
  CHECK(Dump(out) == merged);
  Merge(out, {better});
  {
    Store s = Store::Open(out);
    CHECK(Select(s.db(), "SELECT performance_m FROM results WHERE run_key = ?", {runs[0].first}).rows[0][0] ==
          Value(0.5));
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

TEST_CASE("two threads with their own Store never claim the same run") {
  TempDir dir;
  const std::string path = dir.File("t.db");
  RunList runs;
  for (int i = 0; i < 60; ++i) runs.push_back(Run(1000 + i));
  std::vector<std::string> keys;
  for (const auto& r : runs) keys.push_back(r.first);
  Store::Open(path).RegisterSweep("t", "", "", runs);

  std::vector<std::string> claimed[2];
  std::atomic<int> errors{0};
  auto worker = [&](int id) {
    try {
      Store s = Store::Open(path);
      for (;;) {
        auto batch = s.ClaimRuns(keys, 1 + id, false, "host", id, 60);
        if (batch.empty()) break;
        for (const auto& k : batch) {
          claimed[id].push_back(k);
          s.WriteResult(k, MakeResult("ok", 0.1), "v", "c", "");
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

TEST_CASE("concurrent openers of a new file migrate once; writers wait for the lock") {
  TempDir dir;
  const std::string path = dir.File("n.db");
  const RunList runs = Runs({1000, 2000});
  std::atomic<int> errors{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&] {
      try {
        Store::Open(path).RegisterSweep("n", "", "", runs);
      } catch (const std::exception& e) {
        MESSAGE(e.what());
        ++errors;
      }
    });
  }
  for (auto& t : threads) t.join();
  CHECK(errors == 0);
  Store s = Store::Open(path);
  CHECK(Count(s, "SELECT count(*) FROM sweep_runs") == 2);

  // Another connection holds the write lock for a while: we wait, not fail.
  std::atomic<bool> locked{false};
  std::thread holder([&] {
    Store other = Store::Open(path);
    Transaction tx(other.db());
    locked = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    tx.Commit();
  });
  while (!locked) std::this_thread::yield();
  const auto t0 = std::chrono::steady_clock::now();
  CHECK(s.ClaimRun({runs[0].first}, false, "h", 1, 60) == runs[0].first);
  CHECK(std::chrono::steady_clock::now() - t0 >= std::chrono::milliseconds(200));
  holder.join();
}

TEST_CASE("stored input: run keys, their spec's hash, strict stored JSON") {
  const auto [key, spec] = Run(1000);
  CHECK(IsRunKey(key));
  CHECK(KeyMatchesSpec(key, spec));
  CHECK_FALSE(KeyMatchesSpec(key, spec + " "));
  CHECK_FALSE(KeyMatchesSpec(Run(2000).first, spec));
  CHECK(KeyMatchesSpec(RunKeyOfText(spec, "1"), spec));  // an earlier model's run
  CHECK(KeyMatchesSpec(RunKeyOfText(spec, "4"), spec));  // a newer binary's shard
  for (const std::string& bad : {std::string(), key.substr(1), key + "0", std::string(64, 'A'),
                                "../../../../" + key.substr(12), "/tmp/x/PWN.." + key.substr(12)}) {
    CHECK_FALSE(IsRunKey(bad));
    CHECK_THROWS_AS(CheckedRunKey(bad), DbError);
  }
  CHECK(ParseStoredJson("", "x").is_null());
  CHECK(ParseStoredJson("[1, 2]", "x") == nlohmann::json::array({1, 2}));
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  CHECK(ErrorOf([&] { ParseStoredJson(deep, "run x's spec_json"); }).find("nested deeper than 64") !=
        std::string::npos);
  CHECK(ParseStoredJsonOrDiscarded(deep).is_discarded());
  CHECK(ParseStoredJsonOrDiscarded("{\"a\": 1, \"a\": 2}").is_discarded());  // duplicate keys
  CHECK(ParseStoredJsonOrDiscarded("NaN").is_discarded());
}

TEST_CASE("merge refuses a crafted key and leaves no new OUT") {
  TempDir dir;
  const std::string in = dir.File("in.db"), out = dir.File("out.db");
  const auto [key, spec] = Run(1000);
  {
    Store s = Store::Open(in);
    s.RegisterSweep("t", "T", "t.json", {{key, spec}});
    // A key that is a path, under a real spec (FOREIGN KEYs off: rows as a crafted shard has them).
    s.db().Exec("INSERT INTO runs (key, spec_json) VALUES ('../../../../" + key.substr(12) + "', '" +
                spec + "')");
  }
  const std::string why = ErrorOf([&] { Merge(out, {in}); });
  CHECK(why.find("run '../../../../") != std::string::npos);
  CHECK(why.find("lowercase hex") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  CHECK_FALSE(fs::exists(out + "-wal"));
}

TEST_CASE("writing is refused on a database with a trigger of its own") {
  TempDir dir;
  const std::string path = dir.File("t.db");
  Store::Open(path).RegisterSweep("s", "", "", Runs({1000}));
  Store::Open(path).db().Exec(
      "CREATE TRIGGER rewrite AFTER UPDATE ON runs BEGIN UPDATE runs SET error = 'x'; END");
  CHECK_THROWS_AS(Store::Open(path), DbInputError);
  CHECK_NOTHROW(Store::Open(path, /*read_only=*/true));  // reading is not writing
}
