// The run's Judge (engine/pipeline/judge.h): one judge per run, whatever
// the spec's kind.
//   - plain: exactly the spec's MotionJudge;
//   - designed (here the link masses): each point judged on its design's
//     model, exactly the plain run of that design (DesignedSpec) judging the
//     motion, and the design changes the verdict (not vacuous);
//   - the search's score ranks by that judgement (ScoreMotion on a point
//     whose design coordinate is in normalized units).
// The robust kind is checked against an independent worst case in
// tests/crossseed/robust_test.cpp.
#include <doctest/doctest.h>

#include "engine/pipeline/judge.h"
#include "engine/pipeline/local_solve.h"
#include "engine/pipeline/search_score.h"
#include "engine/search/initial_guess.h"

using namespace jumpsweep;

namespace {

// h and h/2: enough steps to exercise the ladder, cheap.
const std::vector<int> kLadder{1, 2};

std::vector<double> Start(const RunSpec& spec, int guess) {
  return MakeStart(guess, 7, kStartPerturbationRad, spec.sim.layout, spec.sim.q_start, spec.sim.q_final);
}

void CheckSame(const MotionVerdict& a, const MotionVerdict& b) {
  CHECK(a.performance == b.performance);
  CHECK(a.feasible == b.feasible);
  CHECK(a.violation == b.violation);
  CHECK(a.violations == b.violations);
}

}  // namespace

TEST_CASE("Judge, plain: the spec's MotionJudge") {
  const RunSpec spec = ResolveRunSpec({{"robot", "biarticular"}});
  const Judge judge(spec, kLadder);
  CHECK(judge.design().empty());
  for (int guess = 0; guess < 3; ++guess) {
    const std::vector<double> x = Start(spec, guess);
    CheckSame(judge(x, {}), MotionJudge(spec, kLadder).Judge(x));
  }
}

TEST_CASE("Judge, designed: each point on its design's model") {
  // The link masses designed (weights in [1, 8], the total kept): every
  // design changes the torques a motion needs.
  const RunSpec spec = ResolveRunSpec({{"robot", "biarticular"}, {"design", {{"masses", {1, 8}}}}});
  const Judge judge(spec, kLadder);
  REQUIRE(judge.design().size() == 4);
  const ScoreContext context(spec, kLadder);
  // The heavy-trunk design as the search sees it: normalized units, and back.
  std::vector<double> u, heavy;
  for (const DesignCoordinate& c : judge.design()) {
    u.push_back(ToSearchUnits(c, c.name == "masses.trunk" ? 8.0 : 1.0));
    heavy.push_back(FromSearchUnits(c, u.back()));
  }
  const std::vector<double> even{4.0, 4.0, 4.0, 4.0};
  int differs = 0;
  for (int guess = 0; guess < 3; ++guess) {
    const std::vector<double> x = Start(spec, guess);
    const MotionVerdict a = judge(x, even), b = judge(x, heavy);
    CheckSame(a, MotionJudge(DesignedSpec(spec, even), kLadder).Judge(x));
    CheckSame(b, MotionJudge(DesignedSpec(spec, heavy), kLadder).Judge(x));
    differs += a.performance != b.performance;
    // The search's point: the motion, then the design coordinates.
    std::vector<double> point = x;
    point.insert(point.end(), u.begin(), u.end());
    const search::MotionScore s = ScoreMotion(context, point);
    CHECK(s.performance == b.performance);
    CHECK(s.feasible == b.feasible);
  }
  CHECK(differs > 0);
}
