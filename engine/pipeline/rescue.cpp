#include "engine/pipeline/rescue.h"

#include <chrono>
#include <iomanip>
#include <sstream>

#include "engine/pipeline/row_judge.h"
#include "engine/search/cmaes.h"
#include "engine/spec/design.h"

namespace jumpsweep {

std::optional<StartResult> Rescue(const RunSpec& spec, const ScoreContext& context,
                                  const search::GlobalSearchResult& global,
                                  const std::vector<StartResult>& rows, const StartRunner& run,
                                  int index) {
  if (spec.search.rescue <= 0 || !global.best.score.feasible) return std::nullopt;
  int restart = -1;
  for (size_t r = 0; r < global.restarts.size(); ++r) {
    if (global.restarts[r].regime != search::RestartRecord::Regime::kScout &&
        global.restarts[r].best.x == global.best.x) {
      restart = static_cast<int>(r);
      break;
    }
  }
  if (restart < 0 || restart >= static_cast<int>(rows.size())) return std::nullopt;
  const StartResult& row = rows[restart];
  const SplitPoint best = Split(context, global.best.x);
  if (row.status == RunStatus::kOk && row.free_points == best.motion) return std::nullopt;

  const auto t0 = std::chrono::steady_clock::now();
  const ScoreContext final_judge(spec, FinalLadder());
  const std::vector<double>& x0 = global.best.x;
  search::CmaesOptions options;
  options.lambda = kRescuePopulation;
  // Its own stream: the run's seed, marked.
  search::Cmaes es(Eigen::Map<const Eigen::VectorXd>(x0.data(), x0.size()), kRescueSigma,
                   StartSeed(spec) ^ 0xC2B2AE3D27D4EB4Full, options);
  std::vector<std::vector<double>> xs(es.lambda());
  std::vector<search::MotionScore> scores(es.lambda());
  std::vector<double> fitness(es.lambda());
  search::Candidate top;  // the best by search::Better
  top.score.fitness = INFINITY;
  int64_t evaluations = 0;
  while (es.stop() == search::SearchStop::kNone && evaluations + es.lambda() <= spec.search.rescue) {
    const auto& pop = es.Ask();
    for (int k = 0; k < es.lambda(); ++k) xs[k].assign(pop[k].data(), pop[k].data() + pop[k].size());
    const auto judge = [&](int k) { scores[k] = ScoreMotion(final_judge, xs[k]); };
    if (run) {
      run(es.lambda(), judge);
    } else {
      for (int k = 0; k < es.lambda(); ++k) judge(k);
    }
    for (int k = 0; k < es.lambda(); ++k) {
      fitness[k] = scores[k].fitness;
      if (search::Better(scores[k], top.score)) top = {search::Clamp(context.box, xs[k]), scores[k]};
    }
    es.Tell(fitness);
    evaluations += es.lambda();
  }
  if (top.x.empty()) return std::nullopt;  // a budget below one generation

  StartResult s;
  s.index = index;
  s.origin = StartOrigin::kRescue;
  std::ostringstream guess;
  const search::RestartRecord& rescued = global.restarts[restart];
  guess << "rescue of restart " << rescued.restart << " (" << search::RoundLabel(rescued) << "lambda "
        << es.lambda() << ", sigma " << kRescueSigma << ", final judge)";
  s.guess = guess.str();
  s.evaluations = evaluations;
  s.iterations = es.generation();
  s.termination = es.stop() == search::SearchStop::kNone ? "budget" : search::SearchStopName(es.stop());
  const SplitPoint p = Split(context, top.x);
  s.free_points = p.motion;
  s.design = DesignValues(spec, DesignedSpec(spec, p.design));
  JudgeRow(final_judge.judge, p.design, &s);
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace jumpsweep
