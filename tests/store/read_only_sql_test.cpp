// ReadOnlySql: `jumpsweep sql`, read-only and within its limits.
#include "engine/store/read_only_sql.h"

#include <doctest/doctest.h>
#include <sqlite3.h>

#include <filesystem>

#include "engine/store/migrations.h"
#include "tests/store/store_fixture.h"

using namespace jumpsweep;
using namespace jumpsweep::store;
using namespace jumpsweep::store_test;
namespace fs = std::filesystem;

TEST_CASE("ReadOnlySql allows one SELECT and refuses everything else") {
  TempDir dir;
  const std::string path = dir.File("sql.db");
  {
    Store s = Store::Open(path);
    RunQueue(s).RegisterSweep("x", "", "", Runs({1000, 2000}));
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
  CHECK(ErrorOf([&] { ReadOnlySql(path, "SELECT 1; SELECT 2"); }).find("exactly one statement") !=
        std::string::npos);
  CHECK(!fs::exists(dir.File("other.db")));
  CHECK(Dump(path) == before);
  CHECK(SchemaVersion(Store::Open(path, true).db()) == LatestSchemaVersion());
}

TEST_CASE(
    "ReadOnlySql stops a statement at its limits: time, rows, bytes, a value, SQLite's heap") {
  TempDir dir;
  const std::string path = dir.File("l.db");
  RegisterIn(path, "s", "", "", Runs({1000}));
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
