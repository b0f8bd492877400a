// Store: opening a database file (created, migrated, refused), in a temporary directory.
#include "engine/store/store.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "engine/store/migrations.h"
#include "engine/store/read_only_sql.h"
#include "tests/store/store_fixture.h"

using namespace jumpsweep;
using namespace jumpsweep::store;
using namespace jumpsweep::store_test;
namespace fs = std::filesystem;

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

TEST_CASE("concurrent openers of a new file migrate once; writers wait for the lock") {
  TempDir dir;
  const std::string path = dir.File("n.db");
  const RunList runs = Runs({1000, 2000});
  std::atomic<int> errors{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&] {
      try {
        RegisterIn(path, "n", "", "", runs);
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
  CHECK(RunQueue(s).ClaimRun({runs[0].first}, false, "h", 1, 60) == runs[0].first);
  CHECK(std::chrono::steady_clock::now() - t0 >= std::chrono::milliseconds(200));
  holder.join();
}

TEST_CASE("writing is refused on a database with a trigger of its own") {
  TempDir dir;
  const std::string path = dir.File("t.db");
  RegisterIn(path, "s", "", "", Runs({1000}));
  Store::Open(path).db().Exec(
      "CREATE TRIGGER rewrite AFTER UPDATE ON runs BEGIN UPDATE runs SET error = 'x'; END");
  CHECK_THROWS_AS(Store::Open(path), DbInputError);
  CHECK_NOTHROW(Store::Open(path, /*read_only=*/true));  // reading is not writing
}
