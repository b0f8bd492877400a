// Queries: `jumpsweep query` filters, columns and injection attempts.
#include "engine/store/queries.h"

#include <doctest/doctest.h>

#include <algorithm>

#include "engine/store/results.h"
#include "tests/store/store_fixture.h"

using namespace jumpsweep;
using namespace jumpsweep::store;
using namespace jumpsweep::store_test;

TEST_CASE("query: filters, columns, run keys, injection attempts") {
  TempDir dir;
  Store s = Store::Open(dir.File("q.db"));
  const RunList runs = {Run(5000), Run(10000), Run(15000, "monoarticular")};
  RunQueue(s).RegisterSweep("q", "", "", runs);
  RunQueue(s).RegisterSweep("other", "", "", {Run(99000)});
  Results(s).Write(runs[0].first, MakeResult("ok", 0.30), "v", "c", "");
  Results(s).Write(runs[1].first, MakeResult("ok", 0.40), "v", "c", "");

  Table t = Queries(s).Query("q", {"robot=biarticular", "jump_height_m >= 0.35"},
                             {"key", "stiffness", "jump_height_m"});
  CHECK(t.header == std::vector<std::string>{"key", "stiffness", "jump_height_m"});
  REQUIRE(t.rows.size() == 1);
  CHECK(t.rows[0][0] == Value(runs[1].first));
  CHECK(ValueToString(t.rows[0][1]) == "10000");

  CHECK(Queries(s).Query("q", {}).rows.size() == 3);  // all runs, results left-joined
  CHECK(Queries(s).Query("", {}).rows.size() == 4);
  CHECK(Queries(s).Query("q", {"status != ok"}).rows.size() == 1);
  CHECK(Queries(s).Query("q", {"robot~mono%"}).rows.size() == 1);
  CHECK(Queries(s).Query("q", {"spring.stiffness<12000"}).rows.size() == 2);
  CHECK(Queries(s).Query("q", {"activation_angle_deg=-90"}).rows.size() == 3);
  CHECK(Queries(s).Query("q", {"robot='biarticular'"}).rows.size() == 2);
  CHECK(Names(Queries(s).Query("q", {}, {"stiffness"}, "-stiffness")) ==
        std::vector<std::string>{"15000", "10000", "5000"});
  CHECK(Queries(s).Query("q", {}, {"key"}, "", 1).rows.size() == 1);
  CHECK(Queries(s).Query("q", {}, {"spring.r_knee"}).rows[0][0] == Value(0.03));

  // Values are bound, never spliced: a quote trick matches nothing.
  CHECK(Queries(s).Query("q", {"robot=biarticular' OR '1'='1"}).rows.empty());
  CHECK(Queries(s).Query("q", {"robot=x\" OR \"1\"=\"1"}).rows.empty());
  // Column names come from an allowlist.
  CHECK_THROWS_AS(Queries(s).Query("q", {}, {"robot;DROP TABLE runs"}), QueryError);
  CHECK_THROWS_AS(Queries(s).Query("q", {"robot;DROP TABLE runs=1"}), QueryError);
  CHECK(ErrorOf([&] { Queries(s).Query("q", {"nosuch=1"}); }).find("unknown column 'nosuch'") !=
        std::string::npos);
  CHECK_THROWS_AS(Queries(s).Query("q", {"robot"}), QueryError);
  CHECK_THROWS_AS(Queries(s).Query("q", {"=3"}), QueryError);
  CHECK_THROWS_AS(Queries(s).Query("q", {}, {"key"}, "1; DROP TABLE runs"), QueryError);
  CHECK_THROWS_AS(Queries(s).Query("nosweep", {}), QueryError);
  // A LIKE pattern over SQLite's limit (50000 bytes) is bad input, not a
  // database error (found by tests/fuzz/query_fuzz.cpp).
  CHECK(Queries(s).Query("q", {"robot~" + std::string(50000, '%')}).rows.size() == 3);
  CHECK_THROWS_AS(Queries(s).Query("q", {"robot~" + std::string(50001, 'a')}), QueryError);
  CHECK(ErrorOf([&] {
          Queries(s).Query("q", {"robot~" + std::string(50001, 'a')});
        }).find("more than SQLite's limit of 50000") != std::string::npos);
  CHECK(Count(s, "SELECT count(*) FROM runs") == 4);

  // The allowlist is v_results' columns plus key.
  const auto cols = Queries(s).QueryColumns();
  CHECK(std::find(cols.begin(), cols.end(), "jump_height_m") != cols.end());
  CHECK(std::find(cols.begin(), cols.end(), "stiffness") != cols.end());
  // The documented view query works.
  CHECK(
      Select(s.db(), "SELECT robot, stiffness, activation_angle_deg, jump_height_m FROM v_results")
          .rows.size() == 2);
}
