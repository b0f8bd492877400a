#include "engine/pipeline/optimize.h"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <sstream>

#include "engine/pipeline/judge.h"
#include "engine/pipeline/rescue.h"
#include "engine/pipeline/row_judge.h"
#include "engine/pipeline/search_score.h"
#include "engine/pipeline/walk.h"
#include "engine/spec/design.h"

namespace jumpsweep {
namespace {

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// 1. The global stage's rows, one per restart in restart order, each its
// best point judged by the final judge (h .. h/64) at the point's own design.
void GlobalRows(const RunSpec& spec, const ScoreContext& context, const search::GlobalSearchResult& global,
                std::vector<StartResult>* starts) {
  const Judge judge(spec, FinalLadder());
  for (const auto& r : global.restarts) {
    StartResult s;
    s.index = static_cast<int>(starts->size());
    s.origin = StartOrigin::kGlobal;
    // BIPOP's restarts say their regime and step: "(lambda 7, small, sigma
    // 0.0213, from best)".
    std::ostringstream regime;
    const bool scout = r.regime == search::RestartRecord::Regime::kScout;
    if (scout) {
      regime << ", sigma " << std::setprecision(3) << r.sigma << ", at h";
    } else if (r.regime != search::RestartRecord::Regime::kNone) {
      regime << (r.regime == search::RestartRecord::Regime::kSmall ? ", small" : ", large")
             << ", sigma " << std::setprecision(3) << r.sigma;
    }
    s.guess = std::string(scout ? "cmaes scout " : "cmaes restart ") + std::to_string(r.restart) + " (" +
              search::RoundLabel(r) + "lambda " + std::to_string(r.lambda) + regime.str() + ", from " +
              r.start + ")";
    s.evaluations = r.evaluations;
    s.iterations = r.generations;
    s.termination = search::SearchStopName(r.stop);
    if (r.verified > 0) {
      s.termination += "; final judge: " + std::to_string(r.verified) + " verified, " +
                       std::to_string(r.rejected) + " rejected";
    }
    s.wall_time_s = r.wall_time_s;
    const SplitPoint p = Split(context, r.best.x);
    s.free_points = p.motion;
    s.design = DesignValues(spec, DesignedSpec(spec, p.design));
    JudgeRow(judge, p.design, &s);
    // The search saw h and h/8; the restart's earlier bests are the
    // fallbacks when its best fails at a step it did not see. Motions on
    // the run's own model only: a co-design restart's earlier bests sit at
    // other designs, and are not tried.
    if (s.status == RunStatus::kInfeasible && !r.history.empty() && judge.design().empty()) {
      std::vector<const std::vector<double>*> back;
      for (auto it = r.history.rbegin(); it != r.history.rend(); ++it) back.push_back(&it->x);
      FallBack(spec, judge, back, [&](int i) {
        return "the restart's best " + std::to_string(i + 1) + " improvement(s) before its last, "
               "the newest it accepts";
      }, &s);
    }
    starts->push_back(std::move(s));
  }
}

// 4. The stored motions' rows, after the run's own search (whose rows are a
// function of its spec alone, whatever the database held): each replayed
// as it is at the nominal design and judged by this run's final judge, the
// kStoredPolish best feasible polished.
void StoredRows(const RunSpec& spec, const std::vector<StoredStart>& stored, const StartRunner& run,
                std::vector<StartResult>* starts) {
  const std::vector<double> nominal = NominalDesign(spec);
  std::vector<StartResult> replays(stored.size());
  run(static_cast<int>(stored.size()), [&](int i) {
    const int layout_size = 3 * spec.sim.layout.num_free;
    StartResult& s = replays[i];
    if (static_cast<int>(stored[i].free_points.size()) != layout_size) {
      s.status = RunStatus::kFailed;
      s.error = "stored motion has " + std::to_string(stored[i].free_points.size()) +
                " control points, the run's layout " + std::to_string(layout_size);
    } else {
      const auto t_replay = std::chrono::steady_clock::now();
      s = ReplayCandidate(spec, stored[i].free_points, 0, nominal);
      s.wall_time_s = Seconds(t_replay);
    }
  });
  std::vector<int> feasible_replays;
  for (size_t i = 0; i < stored.size(); ++i) {
    StartResult& s = replays[i];
    s.index = static_cast<int>(starts->size());
    s.origin = StartOrigin::kStored;
    s.guess = "replay of " + stored[i].run_key.substr(0, 12);
    s.donor_key = stored[i].run_key;
    if (s.status == RunStatus::kOk) feasible_replays.push_back(static_cast<int>(i));
    starts->push_back(s);
  }
  // Best first; ties by the order they were offered in: deterministic.
  std::stable_sort(feasible_replays.begin(), feasible_replays.end(), [&](int a, int b) {
    return replays[a].performance > replays[b].performance;
  });
  if (static_cast<int>(feasible_replays.size()) > kStoredPolish) feasible_replays.resize(kStoredPolish);
  const int first_polish = static_cast<int>(starts->size());
  starts->resize(first_polish + feasible_replays.size());
  run(static_cast<int>(feasible_replays.size()), [&](int j) {
    const StoredStart& d = stored[feasible_replays[j]];
    StartResult s = PolishCandidate(spec, d.free_points, first_polish + j,
                                    "replay of " + d.run_key.substr(0, 12), nominal);
    s.origin = StartOrigin::kStored;
    s.donor_key = d.run_key;
    (*starts)[first_polish + j] = std::move(s);
  });
}

}  // namespace

RunResult Optimize(const RunSpec& spec, const StartRunner& for_each_start,
                   const std::vector<StoredStart>& stored) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto run = [&](int n, const std::function<void(int)>& fn) {
    if (for_each_start) {
      for_each_start(n, fn);
    } else {
      for (int i = 0; i < n; ++i) fn(i);
    }
  };
  std::vector<StartResult> starts;
  // 1. Global stage: restarted CMA-ES, each restart one row.
  const ScoreContext context(spec);
  search::GlobalSearchResult global;
  if (spec.search.evaluations > 0) {
    global = GlobalSearchOf(spec, context, StartSeed(spec), run);
    GlobalRows(spec, context, global, &starts);
    // The global best, when the final judge rejected it (rescue.h).
    if (auto rescued = Rescue(spec, context, global, starts, run, static_cast<int>(starts.size()))) {
      starts.push_back(std::move(*rescued));
    }
    // The ridge walk of the best feasible row so far (walk.h).
    if (auto walked = WalkBestRow(spec, context, starts, static_cast<int>(starts.size()))) {
      starts.push_back(std::move(*walked));
    }
  }
  // 2. Local starts (at the nominal design) and the polish of the best
  // distinct global candidates (each at its own design), all independent,
  // in parallel.
  const int first_local = static_cast<int>(starts.size());
  std::vector<std::function<StartResult(int)>> jobs;
  const RunSpec local = DesignedSpec(spec, NominalDesign(spec));
  const auto local_design = DesignValues(spec, local);
  for (int i = 0; i < spec.starts; ++i) {
    jobs.push_back([&local, &local_design, i](int index) {
      StartResult s = OptimizeStart(local, i);
      s.index = index;
      s.design = local_design;
      return s;
    });
  }
  for (const search::RestartRecord* r : search::DistinctBest(global, spec.search.polish)) {
    jobs.push_back([&spec, &context, r](int index) {  // global rows are 0.. in restart order
      const SplitPoint p = Split(context, r->best.x);
      return PolishCandidate(spec, p.motion, index, "start " + std::to_string(r->restart), p.design);
    });
  }
  starts.resize(first_local + jobs.size());
  run(static_cast<int>(jobs.size()), [&](int j) { starts[first_local + j] = jobs[j](first_local + j); });
  // 4. Stored motions.
  StoredRows(spec, stored, run, &starts);
  RunResult r = CombineStarts(spec, std::move(starts));
  for (const auto& p : global.progress) {
    r.search_progress.push_back({static_cast<double>(p.evaluations), p.wall_time_s, p.performance});
  }
  r.wall_time_s = Seconds(t0);
  return r;
}

}  // namespace jumpsweep
