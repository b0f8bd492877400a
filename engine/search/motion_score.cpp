#include "engine/search/motion_score.h"

#include <algorithm>
#include <cmath>

#include "engine/search/initial_guess.h"
#include "engine/spec/robust.h"
#include "engine/sim/simulate.h"
#include "engine/sim/simulate_double.h"

namespace jumpsweep::search {

ScoreContext::ScoreContext(const RunSpec& spec)
    : model(spec.Model()),
      sim(spec.sim),
      splines(MakeJointSplines(spec.sim)),
      limits(LimitsOf(spec)),
      penalty(spec.search.penalty),
      spec(spec),
      design(DesignCoordinates(spec)),
      num_motion(3 * spec.sim.layout.num_free) {
  const int F = spec.sim.layout.num_free;
  for (int i = 0; i < num_motion; ++i) {
    lower.push_back(kJointLower[i / F]);
    upper.push_back(kJointUpper[i / F]);
  }
  for (const auto& [name, s] : RobustSpecs(spec)) robust.push_back({s.Model(), s.sim});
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

MotionScore ScoreMotion(const ScoreContext& c, const std::vector<double>& x) {
  // Reused per thread: this is the search's inner loop, allocation-free.
  thread_local std::vector<double> clamped;
  thread_local Trajectory<double> tr;
  clamped.assign(x.begin(), x.end());
  double box = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    clamped[i] = std::clamp(x[i], c.lower[i], c.upper[i]);
    box += std::abs(x[i] - clamped[i]);
  }
  MotionSummary s;
  if (c.design.empty()) {
    Simulate<double>(c.model, c.sim, c.splines, clamped.data(), &tr);
    s = Summarize(c.limits, c.model, tr, /*describe=*/false);
  } else {
    // The design's own model (its spring, its masses); the motion is the same.
    std::vector<double> values(c.design.size());
    for (size_t d = 0; d < values.size(); ++d) {
      values[d] = FromSearchUnits(c.design[d], clamped[c.num_motion + d]);
    }
    const RobotModel model = DesignedSpec(c.spec, values).Model();
    Simulate<double>(model, c.sim, c.splines, clamped.data(), &tr);
    s = Summarize(c.limits, model, tr, /*describe=*/false);
  }
  MotionScore m;
  m.feasible = s.feasibility.feasible;
  m.performance = s.performance;
  m.violation = s.feasibility.violation;
  for (const ScoreContext::Scenario& sc : c.robust) {  // the worst case (robust objective)
    Simulate<double>(sc.model, sc.sim, c.splines, clamped.data(), &tr);
    const MotionSummary r = Summarize(c.limits, sc.model, tr, /*describe=*/false);
    m.feasible = m.feasible && r.feasibility.feasible;
    m.performance = std::min(m.performance, r.performance);
    m.violation += r.feasibility.violation;
  }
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

}  // namespace jumpsweep::search
