// The best-known values of the search-quality benchmark
// (reports/best_known.json, written by jumpsweep_search_bench best-known)
// are real motions: each one's free points, simulated now, are feasible for
// its cell and jump exactly the recorded height. A physics change that
// alters them fails here, and the values must then be established again.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>

#include "engine/spec/run_motion.h"
#include "engine/sim/summary.h"

using namespace jumpsweep;

TEST_CASE("every best-known value is a feasible motion of its cell, replayed exactly") {
  std::ifstream in(std::string(JUMPSWEEP_REPORTS_DIR) + "/best_known.json");
  REQUIRE(in.good());
  const nlohmann::json known = nlohmann::json::parse(in);
  CHECK(known.at("_model_version") == kModelVersion);
  int cells = 0;
  for (auto it = known.begin(); it != known.end(); ++it) {
    if (it.key()[0] == '_') continue;
    ++cells;
    const nlohmann::json& c = *it;
    const RunSpec spec = ResolveRunSpec(c.at("keys"));
    const auto x = c.at("free_points").get<std::vector<double>>();
    const MotionSummary s = Summarize(spec, spec.Model(), SimulateMotion(spec, x));
    INFO(it.key());
    for (const auto& v : s.feasibility.violations) MESSAGE(v);
    CHECK(s.feasibility.feasible);
    CHECK(s.jumps == 1);
    CHECK(s.min_clearance_m >= 0);
    // To the last bits: a warm-started contact LCP may pick another,
    // equally valid basis of a degenerate sticking contact (1e-11 m seen).
    CHECK(std::abs(s.performance - c.at("value_m").get<double>()) < 1e-9);
    for (const auto& own : c.at("own_runs_m")) {
      if (own.is_number()) CHECK(own.get<double>() <= c.at("value_m").get<double>() + 1e-12);
    }
  }
  CHECK(cells == 8);
}
