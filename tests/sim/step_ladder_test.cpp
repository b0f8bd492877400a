// The step ladder (MODEL.md §7): the final judge of a stored row, h .. h/64,
// holds every step that the replays at h/2, h/4 and h/8 judge on their own
// four-step ladders, with the same J bit for bit, and its drift (the spread
// of J over the ladder) bounds theirs.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "engine/search/initial_guess.h"
#include "engine/sim/step_ladder.h"
#include "engine/spec/motion_judge.h"

using namespace jumpsweep;

TEST_CASE("the final ladder holds every replay's steps, and its spread bounds theirs") {
  for (const char* task : {"vertical", "broad"}) {
    INFO(task);
    const RunSpec spec = ResolveRunSpec({{"robot", "biarticular"}, {"task", task}});
    const std::vector<double> x = MakeInitialGuess(InitialGuess::kHoldExtend, spec.sim.layout,
                                                   spec.sim.q_start, spec.sim.q_final);
    const MotionVerdict final_judge = MotionJudge(spec, FinalLadder()).Judge(x);
    const LadderJudgement& f = final_judge.nominal;
    REQUIRE(f.steps.size() == 7);
    REQUIRE(f.simulated);
    double lo = INFINITY, hi = -INFINITY;
    for (const MotionSummary& s : f.steps) lo = std::min(lo, s.performance), hi = std::max(hi, s.performance);
    const double scale = std::max(std::abs(f.performance), 0.001);
    CHECK(f.drift == doctest::Approx((hi - lo) / scale).epsilon(1e-12));
    for (int d : {2, 4, 8}) {
      INFO("replay at h/" << d);
      RunSpec replay = spec;
      replay.sim.dt_s = spec.sim.dt_s / d;
      const LadderJudgement r = MotionJudge(replay).Judge(x).nominal;
      REQUIRE(r.steps.size() == FullLadder().size());
      int k = 0;
      while (FinalLadder()[k] != d) ++k;
      for (size_t i = 0; i < r.steps.size(); ++i) {
        CHECK(r.dt_s[i] == f.dt_s[k + i]);
        CHECK(r.steps[i].performance == f.steps[k + i].performance);
        CHECK(r.steps[i].feasibility.feasible == f.steps[k + i].feasibility.feasible);
      }
      // In metres: the replay's spread is part of the final judge's.
      CHECK(r.drift * std::max(std::abs(r.performance), 0.001) <= f.drift * scale + 1e-15);
      if (final_judge.feasible) CHECK(r.feasible);
    }
  }
}

TEST_CASE("the drift is the spread of J over the ladder, not its distance from J(h)") {
  // Table VIII's winner of the model-version-4 paper sweep (conventional,
  // broad): J = 0.23584 m at h, 0.23640 at h/2 (the largest), 0.23557 at
  // h/64 (the smallest), so J(h) lies inside the range and the spread (0.35 %)
  // is larger than the largest distance from J(h) (0.24 %).
  const RunSpec spec = ResolveRunSpec({{"robot", "conventional"}, {"task", "broad"}});
  const std::vector<double> x{-0.39602371246456525, -0.17030926651679817, 3.141592653589793,
                              2.8859702322189693,   2.5206751010269945,   -2.167958030683167,
                              -1.8075143197811334,  -3.1237939028221744,  -2.0547146766677726,
                              -1.823792419082247,   1.305546276086651,    -1.2766362710838506,
                              -1.003666270152523,   1.6878879389150592,   0.0798285179062135};
  const MotionVerdict v = MotionJudge(spec, FinalLadder()).Judge(x);
  for (const auto& why : v.violations) MESSAGE(why);
  CHECK(v.feasible);
  const LadderJudgement& f = v.nominal;
  double lo = INFINITY, hi = -INFINITY, farthest = 0;
  for (const MotionSummary& s : f.steps) {
    lo = std::min(lo, s.performance), hi = std::max(hi, s.performance);
    farthest = std::max(farthest, std::abs(s.performance - f.performance));
  }
  REQUIRE(lo < f.performance);
  REQUIRE(f.performance < hi);
  CHECK(f.drift == doctest::Approx((hi - lo) / f.performance).epsilon(1e-12));
  CHECK(f.drift > 1.2 * farthest / f.performance);
  // A step drift limit between the two is broken by the spread alone.
  RunSpec tight = spec;
  tight.limits.step_drift = 0.5 * (f.drift + farthest / f.performance);
  const MotionVerdict t = MotionJudge(tight, FinalLadder()).Judge(x);
  CHECK_FALSE(t.feasible);
  CHECK(t.violation > 0);
}

TEST_CASE("the search's deeper touchdown zone sees a near miss that only h/2 and h/4 sample") {
  // A global winner of the default biarticular cell (0.270 m): its heel
  // swings past the ground at 12 mm/s, sampled 0.133 mm above it at h and
  // 0.1005 mm at h/8, but 0.099 mm at h/2 and 0.093 mm at h/4, inside the
  // 0.1 mm zone. Judged at the search's steps {h, h/8} with the limits
  // themselves it passes, and the final judge rejects it; with the search's
  // margins (the zone / (1 - search.touchdown_margin) = 0.4 mm) the search
  // sees the near miss at its own steps.
  const RunSpec spec = ResolveRunSpec(nlohmann::json::object());
  const std::vector<double> x{2.8426946494201872, 1.9629707853084277,  1.1155148640702035,
                              -1.0795335609055707, 0.7435250565811169, -2.2573880241187756,
                              -2.648454035422391,  0.0,                -5.010625858305891e-08,
                              0.0,                 0.3420484240339187, 1.4717695946713223,
                              -0.3767220707287188, -2.8125567455775315, 1.972595627360181};
  const std::vector<int> search_steps{1, 8};
  const MotionVerdict plain = MotionJudge(spec, search_steps).Judge(x);
  CHECK(plain.feasible);
  const MotionVerdict final_judge = MotionJudge(spec, FinalLadder()).Judge(x);
  CHECK_FALSE(final_judge.feasible);
  bool near_miss = false;
  for (const std::string& v : final_judge.violations) {
    near_miss = near_miss || (v.rfind("at h/4: heel passes within 0.1 mm", 0) == 0);
  }
  CHECK(near_miss);
  const MotionVerdict searched = MotionJudge(spec, search_steps, INFINITY, SearchMargins(spec)).Judge(x);
  CHECK_FALSE(searched.feasible);
  bool seen = false;
  for (const std::string& v : searched.violations) {
    seen = seen || (v.find("heel passes within 0.4") != std::string::npos);
  }
  CHECK(seen);
}

TEST_CASE("a ladder that takes its first step from a judgement at h judges as one that simulates it") {
  for (const char* task : {"vertical", "broad"}) {
    const RunSpec spec = ResolveRunSpec({{"robot", "biarticular"}, {"task", task}});
    const StepLadder ladder(spec.sim, {1, 8}), at_h_only(spec.sim, {1});
    const RobotModel model = spec.Model();
    for (InitialGuess guess : {InitialGuess::kHoldExtend, InitialGuess::kSequenced, InitialGuess::kLinear}) {
      const std::vector<double> x = MakeInitialGuess(guess, spec.sim.layout, spec.sim.q_start, spec.sim.q_final);
      for (double stop_above : {double(INFINITY), 0.5}) {
        for (bool describe : {false, true}) {
          INFO(task << ", " << InitialGuessName(guess) << ", stop above " << stop_above << ", describe " << describe);
          const LadderJudgement h = JudgeOnLadder(model, at_h_only, spec.limits, x.data(), describe);
          const LadderJudgement a =
              JudgeOnLadder(model, ladder, spec.limits, x.data(), describe, nullptr, stop_above);
          const LadderJudgement b =
              JudgeOnLadder(model, ladder, spec.limits, x.data(), describe, nullptr, stop_above, &h);
          CHECK(a.feasible == b.feasible);
          CHECK(a.violation == b.violation);
          CHECK(a.performance == b.performance);
          CHECK(a.drift == b.drift);
          CHECK(a.drift_divisor == b.drift_divisor);
          CHECK(a.complete == b.complete);
          CHECK(a.simulated == b.simulated);
          CHECK(a.simulated_at_h == b.simulated_at_h);
          CHECK(a.error == b.error);
          CHECK(a.lcp_fallbacks == b.lcp_fallbacks);
          CHECK(a.violations == b.violations);
          REQUIRE(a.steps.size() == b.steps.size());
          for (size_t i = 0; i < a.steps.size(); ++i) {
            CHECK(a.steps[i].performance == b.steps[i].performance);
            CHECK(a.steps[i].feasibility.violation == b.steps[i].feasibility.violation);
          }
        }
      }
    }
  }
  // A judgement at another step, or a trajectory asked for, is refused.
  const RunSpec spec = ResolveRunSpec(nlohmann::json::object());
  const std::vector<double> x = MakeInitialGuess(InitialGuess::kLinear, spec.sim.layout, spec.sim.q_start,
                                                 spec.sim.q_final);
  RunSpec finer = spec;
  finer.sim.dt_s = spec.sim.dt_s / 2;
  const LadderJudgement at_h2 = JudgeOnLadder(spec.Model(), StepLadder(finer.sim, {1}), spec.limits, x.data());
  CHECK_THROWS_AS(JudgeOnLadder(spec.Model(), StepLadder(spec.sim, {1, 8}), spec.limits, x.data(), false, nullptr,
                                INFINITY, &at_h2),
                  std::invalid_argument);
  const LadderJudgement at_h = JudgeOnLadder(spec.Model(), StepLadder(spec.sim, {1}), spec.limits, x.data());
  Trajectory<double> tr;
  CHECK_THROWS_AS(JudgeOnLadder(spec.Model(), StepLadder(spec.sim, {1, 8}), spec.limits, x.data(), false, &tr,
                                INFINITY, &at_h),
                  std::invalid_argument);
}
