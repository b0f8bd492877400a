#include "engine/pipeline/winner.h"

#include <limits>
#include <string>

#include "engine/common/check.h"
#include "engine/pipeline/judge.h"
#include "engine/sim/timeseries.h"
#include "engine/spec/design.h"
#include "engine/spec/run_motion.h"

namespace jumpsweep {

RunSpec RowSpec(const RunSpec& spec, const StartResult& row) {
  return row.design.empty() ? DesignedSpec(spec, NominalDesign(spec)) : ApplyDesignValues(spec, row.design);
}

RunResult CombineStarts(const RunSpec& spec, std::vector<StartResult> starts) {
  RunResult r;
  int best_ok = -1, best_any = -1;
  for (const auto& s : starts) {
    // The winner is looked up by index: row i must be start i.
    JS_CHECK(s.index == &s - starts.data(), "start row " + std::to_string(&s - starts.data()) +
                                                " holds index " + std::to_string(s.index));
    if (s.status == RunStatus::kOk && (best_ok < 0 || s.performance > starts[best_ok].performance)) {
      best_ok = s.index;
    }
    if (s.status != RunStatus::kFailed && (best_any < 0 || s.violation < starts[best_any].violation)) {
      best_any = s.index;
    }
  }
  r.starts = std::move(starts);
  if (best_ok >= 0) {
    r.status = RunStatus::kOk;
    r.best_start = best_ok;
  } else if (best_any >= 0) {
    r.status = RunStatus::kInfeasible;
    r.best_start = best_any;
    r.error = "no feasible start; closest (start " + std::to_string(best_any) +
              "): " + r.starts[best_any].error;
  } else {
    r.status = RunStatus::kFailed;
    r.error = r.starts.empty() ? "no starts" : "every start failed; start 0: " + r.starts[0].error;
    return r;
  }
  FillWinner(spec, &r);
  return r;
}

void FillWinner(const RunSpec& spec, RunResult* r) {
  const StartResult& best = r->starts.at(r->best_start);
  r->free_points = best.free_points;
  r->design = best.design;
  r->objective = best.final_cost;
  r->worst_scenario = best.worst_scenario;
  r->robust_performance = best.worst_scenario.empty() ? std::numeric_limits<double>::quiet_NaN()
                                                      : best.performance;
  const RunSpec winner = RowSpec(spec, best);
  const MotionVerdict v = Judge(winner, FinalLadder())(best.free_points, {});
  r->ladder = v.nominal;
  r->converged = v.feasible;
  r->summary = v.nominal.steps.front();  // the nominal model's, at h
  r->samples = TimeSeriesRows(SimulateMotion(winner, best.free_points));
}

}  // namespace jumpsweep
