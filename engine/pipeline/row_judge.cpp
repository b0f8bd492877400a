#include "engine/pipeline/row_judge.h"

#include <algorithm>

namespace jumpsweep {
namespace {

std::string JoinViolations(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : "; ") + x;
  return s;
}

}  // namespace

void ClampToJointBox(const RunSpec& spec, std::vector<double>* x) {
  const int F = spec.sim.layout.num_free;
  const auto &lo = kJointLower, &hi = kJointUpper;
  for (int i = 0; i < 3 * F; ++i) (*x)[i] = std::clamp((*x)[i], lo[i / F], hi[i / F]);
}

void JudgeRow(const Judge& judge, const std::vector<double>& design, StartResult* s) {
  const MotionVerdict v = judge(s->free_points, design, /*describe=*/true);
  const MotionSummary& at_h = v.nominal.steps.front();
  s->lcp_fallbacks = v.nominal.lcp_fallbacks;
  s->performance = v.performance;
  s->jump_height_m = at_h.jump_height_m;
  s->jump_distance_m = at_h.jump_distance_m;
  s->feasible = v.feasible;
  s->violation = v.violation;
  // Robust: the nominal J_perf and the worst case's scenario (NaN and empty
  // for a plain run).
  s->nominal_performance = v.nominal_performance;
  s->worst_scenario = v.worst_scenario;
  if (!v.nominal.simulated_at_h) {
    s->status = RunStatus::kFailed;
    s->error = v.nominal.error;
    return;
  }
  s->status = s->feasible ? RunStatus::kOk : RunStatus::kInfeasible;
  s->error = JoinViolations(v.violations);
}

bool FallBack(const RunSpec& spec, const Judge& judge,
              const std::vector<const std::vector<double>*>& fallbacks,
              const std::function<std::string(int)>& why, StartResult* s) {
  const Judge screen(spec, FinalLadder(), /*stop_above=*/0.0);
  for (size_t i = 0; i < fallbacks.size(); ++i) {
    std::vector<double> y = *fallbacks[i];
    ClampToJointBox(spec, &y);
    if (!screen(y, {}, /*describe=*/false).feasible) continue;
    StartResult back = *s;
    back.free_points = y;
    JudgeRow(judge, {}, &back);
    if (back.status != RunStatus::kOk) continue;
    back.message = (s->message.empty() ? "" : s->message + "; ") + "its last point fails the final judge (" +
                   s->error.substr(0, 160) + "...); the row is " + why(static_cast<int>(i));
    *s = std::move(back);
    return true;
  }
  return false;
}

}  // namespace jumpsweep
