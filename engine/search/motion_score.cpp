#include "engine/search/motion_score.h"

#include <algorithm>
#include <cmath>

namespace jumpsweep::search {

std::vector<double> Clamp(const SearchBox& box, std::vector<double> x) {
  for (size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], box.lower[i], box.upper[i]);
  return x;
}

MotionScore RankMotion(bool feasible, double performance, double violation, double box_distance,
                       double penalty) {
  MotionScore m;
  m.feasible = feasible;
  m.performance = performance;
  m.violation = violation;
  if (m.feasible) {
    m.fitness = -m.performance + box_distance;
  } else if (penalty > 0 && m.violation < kInfeasibleOffset) {
    m.fitness = -m.performance + penalty * m.violation + box_distance;
  } else {
    m.fitness = kInfeasibleOffset + m.violation + box_distance;
  }
  if (!std::isfinite(m.fitness)) m.fitness = kInfeasibleOffset * 10;
  return m;
}

bool Better(const MotionScore& a, const MotionScore& b) {
  if (a.feasible != b.feasible) return a.feasible;
  if (a.feasible) return a.performance > b.performance;
  return a.fitness < b.fitness;
}

}  // namespace jumpsweep::search
