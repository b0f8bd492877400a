// The best-known values of the search-quality benchmark
// (reports/best_known.json, written by jumpsweep_search_bench best-known)
// are real motions: each one's free points, judged now by the final judge
// of a stored row (the ladder h, h/2, ..., h/64, MODEL.md §7), are feasible
// for its cell and jump exactly the recorded height (broad: distance), and stay feasible
// when the run's own step is h/8 (a replay judged on h/8 .. h/64). A physics change that alters them fails
// here, and the values must then be established again.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>

#include "engine/spec/motion_judge.h"
#include "engine/spec/run_motion.h"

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
    const MotionVerdict v = MotionJudge(spec, FinalLadder()).Judge(x);
    INFO(it.key());
    for (const auto& why : v.violations) MESSAGE(why);
    CHECK(v.feasible);
    CHECK(v.nominal.steps.size() == FinalLadder().size());
    const MotionSummary& s = v.nominal.steps.at(0);
    CHECK(s.jumps == 1);
    CHECK(s.min_clearance_m >= 0);
    // To the last bits: a warm-started contact LCP may pick another,
    // equally valid basis of a degenerate sticking contact (1e-11 m seen).
    CHECK(std::abs(v.performance - c.at("value_m").get<double>()) < 1e-9);
    for (const auto& own : c.at("own_runs_m")) {
      if (own.is_number()) CHECK(own.get<double>() <= c.at("value_m").get<double>() + 1e-12);
    }
    // The same motion with the run's step at h/8: judged on h/8 .. h/64.
    nlohmann::json finer = c.at("keys");
    finer["dt"] = spec.sim.dt_s / 8;
    const MotionVerdict f = MotionJudge(ResolveRunSpec(finer)).Judge(x);
    for (const auto& why : f.violations) MESSAGE("dt = h/8: " << why);
    CHECK(f.feasible);
    CHECK(std::abs(f.performance - v.performance) <= 0.01 * v.performance);
  }
  CHECK(cells == 10);  // Table III's three, five of Table IV, Table VIII's two broad jumps
}

// MODEL.md §7, no impacts: the state at which a point leaves the ground is
// not an approach, because its velocity is the step's error. On the
// best-known broad jump the toe's normal velocity at its take-off state
// shrinks by more than 4x per halving of the step (measured on model
// version 5's, 0.6150 m: 2.2e-4 m/s down at h, then 8.0x, 8.4x, 7.9x, about
// h^3): zero in the limit, so a rule on it would be a rule about h.
TEST_CASE("the best-known broad jump's toe leaves the ground at a speed that vanishes with h") {
  std::ifstream in(std::string(JUMPSWEEP_REPORTS_DIR) + "/best_known.json");
  REQUIRE(in.good());
  const nlohmann::json c = nlohmann::json::parse(in).at("VIII broad conventional");
  const auto x = c.at("free_points").get<std::vector<double>>();
  std::vector<double> speed;
  for (const int d : {1, 2, 4, 8}) {
    nlohmann::json keys = c.at("keys");
    const double h = ResolveRunSpec(keys).sim.dt_s;
    keys["dt"] = h / d;
    const Trajectory<double> tr = SimulateMotion(ResolveRunSpec(keys), x);
    REQUIRE(tr.ok);
    int takeoff = -1;  // the toe's last departure: loaded at k - 1, free from k to t_f
    for (int k = 1; k < tr.num_steps; ++k) {
      if (tr.impulse[k](2) == 0 && tr.impulse[k - 1](2) != 0) takeoff = k;
    }
    REQUIRE(takeoff > 0);
    CHECK(takeoff * h / d == doctest::Approx(0.52).epsilon(0.01));
    speed.push_back(std::abs(tr.contact_vel[takeoff](1)));
  }
  INFO("toe speed at take-off (m/s) at h, h/2, h/4, h/8: " << speed[0] << " " << speed[1] << " "
                                                          << speed[2] << " " << speed[3]);
  for (int i = 1; i < 4; ++i) CHECK(speed[i] < speed[i - 1] / 4);
  CHECK(speed[3] < 1e-6);
}
