#include "engine/search/motion_score.h"

#include <algorithm>
#include <cmath>

#include "engine/search/initial_guess.h"
#include "engine/spec/robust.h"

namespace jumpsweep::search {

std::vector<int> SearchLadder(const RunSpec& spec) {
  switch (spec.search.ladder) {
    case SearchSettings::Ladder::kH: return {1};
    case SearchSettings::Ladder::kHAndFinest: return {1, FullLadder().back()};
    case SearchSettings::Ladder::kFull: break;
  }
  return FullLadder();
}

ScoreContext::ScoreContext(const RunSpec& spec)
    : ScoreContext(spec, MotionJudge(spec, SearchLadder(spec),
                                     spec.search.ladder_cutoff > 0 ? spec.search.ladder_cutoff
                                                                   : INFINITY,
                                     SearchMargins(spec))) {}

ScoreContext::ScoreContext(const RunSpec& spec, const std::vector<int>& divisors)
    : ScoreContext(spec, MotionJudge(spec, divisors)) {}

ScoreContext::ScoreContext(const RunSpec& spec, MotionJudge j)
    : judge(std::move(j)),
      penalty(spec.search.penalty),
      spec(spec),
      design(DesignCoordinates(spec)),
      num_motion(3 * spec.sim.layout.num_free) {
  if (spec.search.verify > 0) final_judge = std::make_shared<const MotionJudge>(spec, FinalLadder());
  const int F = spec.sim.layout.num_free;
  for (int i = 0; i < num_motion; ++i) {
    lower.push_back(kJointLower[i / F]);
    upper.push_back(kJointUpper[i / F]);
  }
  for (size_t d = 0; d < design.size(); ++d) {
    lower.push_back(0.0);
    upper.push_back(kDesignSpan);
  }
}

std::vector<double> ClampToLimits(const ScoreContext& c, std::vector<double> x) {
  for (size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], c.lower[i], c.upper[i]);
  return x;
}

SplitPoint Split(const ScoreContext& c, const std::vector<double>& x) {
  const std::vector<double> clamped = ClampToLimits(c, x);
  SplitPoint p;
  p.motion.assign(clamped.begin(), clamped.begin() + c.num_motion);
  for (size_t d = 0; d < c.design.size(); ++d) {
    p.design.push_back(FromSearchUnits(c.design[d], clamped[c.num_motion + d]));
  }
  return p;
}

namespace {

MotionScore ScoreWith(const ScoreContext& c, const MotionJudge& judge, const std::vector<double>& x) {
  // Reused per thread: this is the search's inner loop.
  thread_local std::vector<double> clamped;
  clamped.assign(x.begin(), x.end());
  double box = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    clamped[i] = std::clamp(x[i], c.lower[i], c.upper[i]);
    box += std::abs(x[i] - clamped[i]);
  }
  MotionVerdict v;
  if (c.design.empty()) {
    v = judge.Judge(clamped.data(), /*describe=*/false);
  } else {
    // The design's own model (its spring, its masses); the motion is the same.
    std::vector<double> values(c.design.size());
    for (size_t d = 0; d < values.size(); ++d) {
      values[d] = FromSearchUnits(c.design[d], clamped[c.num_motion + d]);
    }
    const RobotModel model = DesignedSpec(c.spec, values).Model();
    v = judge.Judge(clamped.data(), /*describe=*/false, &model);
  }
  MotionScore m;
  m.feasible = v.feasible;
  m.performance = v.performance;
  m.violation = v.violation;
  if (m.feasible) {
    m.fitness = -m.performance + box;
  } else if (c.penalty > 0 && m.violation < kInfeasibleOffset) {
    m.fitness = -m.performance + c.penalty * m.violation + box;
  } else {
    m.fitness = kInfeasibleOffset + m.violation + box;
  }
  if (!std::isfinite(m.fitness)) m.fitness = kInfeasibleOffset * 10;
  return m;
}

}  // namespace

MotionScore ScoreMotion(const ScoreContext& c, const std::vector<double>& x) {
  return ScoreWith(c, c.judge, x);
}

MotionScore VerifyMotion(const ScoreContext& c, const std::vector<double>& x) {
  return ScoreWith(c, *c.final_judge, x);
}

}  // namespace jumpsweep::search
