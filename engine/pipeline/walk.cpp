#include "engine/pipeline/walk.h"

#include <chrono>

#include "engine/opt/ridge_walk.h"
#include "engine/pipeline/judge.h"
#include "engine/pipeline/row_judge.h"

namespace jumpsweep {

std::optional<StartResult> WalkBestRow(const RunSpec& spec, const ScoreContext& context,
                                       const std::vector<StartResult>& rows, int index) {
  if (spec.search.walk <= 0 || !context.design.empty()) return std::nullopt;
  const StartResult* best = nullptr;
  for (const StartResult& r : rows) {
    if (r.status == RunStatus::kOk && (!best || r.performance > best->performance)) best = &r;
  }
  if (!best) return std::nullopt;
  const auto t0 = std::chrono::steady_clock::now();
  const Judge final_judge(spec, FinalLadder());
  const MotionJudge rules(spec, FullLadder());  // the final judge's limits, h .. h/8
  const RidgeJudge judge = [&](const std::vector<double>& x) -> std::optional<double> {
    const MotionVerdict v = final_judge(x.data(), {}, /*describe=*/false);
    return v.feasible ? std::optional<double>(v.performance) : std::nullopt;
  };
  RidgeWalkOptions options;
  options.max_iterations = spec.search.walk;
  const std::vector<double> lower(context.box.lower.begin(), context.box.lower.begin() + context.num_motion);
  const std::vector<double> upper(context.box.upper.begin(), context.box.upper.begin() + context.num_motion);
  const RidgeWalkResult walk = WalkRidge(rules.model(), rules.ladder(), rules.limits(), lower, upper,
                                         best->free_points, best->performance, judge, options);
  StartResult s;
  s.index = index;
  s.origin = StartOrigin::kPolish;
  s.guess = "ridge walk of start " + std::to_string(best->index);
  s.free_points = walk.x;
  s.evaluations = walk.judged;
  s.iterations = walk.iterations;
  s.termination = walk.stop + " (" + std::to_string(walk.accepted) + " steps taken)";
  JudgeRow(final_judge, {}, &s);
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace jumpsweep
