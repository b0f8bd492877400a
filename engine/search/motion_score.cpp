#include "engine/search/motion_score.h"

#include <algorithm>
#include <cmath>

#include "engine/search/initial_guess.h"
#include "engine/sim/simulate.h"
#include "engine/sim/simulate_double.h"

namespace jumpsweep::search {

ScoreContext::ScoreContext(const RunSpec& spec)
    : model(spec.Model()),
      sim(spec.sim),
      splines(MakeJointSplines(spec.sim)),
      limits(LimitsOf(spec)),
      penalty(spec.search.penalty),
      lower(kJointLower),
      upper(kJointUpper) {}

std::vector<double> ClampToLimits(const ScoreContext& c, std::vector<double> x) {
  const int F = c.sim.layout.num_free;
  for (size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], c.lower[i / F], c.upper[i / F]);
  return x;
}

MotionScore ScoreMotion(const ScoreContext& c, const std::vector<double>& x) {
  // Reused per thread: this is the search's inner loop, allocation-free.
  thread_local std::vector<double> clamped;
  thread_local Trajectory<double> tr;
  clamped.assign(x.begin(), x.end());
  const int F = c.sim.layout.num_free;
  double box = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    clamped[i] = std::clamp(x[i], c.lower[i / F], c.upper[i / F]);
    box += std::abs(x[i] - clamped[i]);
  }
  Simulate<double>(c.model, c.sim, c.splines, clamped.data(), &tr);
  const MotionSummary s = Summarize(c.limits, c.model, tr, /*describe=*/false);
  MotionScore m;
  m.feasible = s.feasibility.feasible;
  m.performance = s.performance;
  m.violation = s.feasibility.violation;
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
