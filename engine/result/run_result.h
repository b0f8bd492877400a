// The outcome of one optimization run (one RunSpec): per-start records, the
// winner's summary, control points and time series. This is what the store
// writes in one transaction and what `optimize --json` prints.
#pragma once

#include <array>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "engine/result/start_origin.h"
#include "engine/result/status.h"
#include "engine/sim/step_ladder.h"
#include "engine/sim/summary.h"
#include "engine/spec/run_spec.h"

namespace jumpsweep {

// One row of a run's search: a global-stage restart, a local (LM) start, a
// polish of a global candidate, or a cross-seeded replay of another run's
// winner, with where it came from.
struct StartResult {
  int index = 0;
  StartOrigin origin = StartOrigin::kLocal;
  std::string guess;            // what it started from: linear, hold-extend, sequenced,
                                // perturbed:<base>, cmaes restart r, polish of start i, ...
  int64_t evaluations = 0;      // double simulations (global) or Ceres iterations + 1 (LM)
  std::string donor_key;        // stored, cross-seed: the run whose winner was replayed
  int pass = 0;                 // cross-seed pass (0: the run's own search)
  double violation = 0;         // graded §7 violation of the final point (0: feasible)
  RunStatus status = RunStatus::kPending;  // kOk | kInfeasible | kFailed once judged
  std::string error;            // failed: why; infeasible: the violations, "; "-joined
  double initial_cost = 0;      // Ceres cost 0.5 |r|^2 at the start
  double final_cost = 0;        // at the end
  double performance = 0;       // J_perf of the final trajectory (re-simulated), m
  double jump_height_m = 0;
  double jump_distance_m = 0;
  bool feasible = false;
  int iterations = 0;           // Ceres iterations, or CMA-ES generations
  std::string termination;      // Ceres termination type (CONVERGENCE, ...), or CMA-ES stop reason
  std::string message;          // Ceres' message
  double wall_time_s = 0;
  std::vector<double> free_points;  // final control points, 3 x num_free
  // Co-design: the design values this row's motion was judged with (the
  // keys' units; masses.* realized, kg). Empty when the run has no design.
  std::vector<std::pair<std::string, double>> design;
  int lcp_fallbacks = 0;
  // Robust objective: `performance` is the worst case over the nominal model
  // and the run's scenarios, `feasible` holds in each; this is the nominal
  // J_perf and the scenario of the worst case ("nominal" when it is the
  // nominal model). NaN and empty for a plain run.
  double nominal_performance = std::numeric_limits<double>::quiet_NaN();
  std::string worst_scenario;
};

struct RunResult {
  RunStatus status = RunStatus::kPending;  // kOk | kInfeasible | kFailed once combined
  std::string error;            // reason when not ok
  int best_start = -1;          // the winner (ok), or the least violating start (infeasible)
  MotionSummary summary;        // of best_start's final trajectory
  double objective = 0;         // best start's final cost
  std::vector<double> free_points;
  std::vector<std::pair<std::string, double>> design;  // the winner's design values (co-design)
  // Robust objective: the run's value (worst case, m) and where it is
  // reached. `summary` is the nominal model's. NaN and empty for a plain run.
  double robust_performance = std::numeric_limits<double>::quiet_NaN();
  std::string worst_scenario;
  // The winner judged by the final judge (MODEL.md §7, the ladder h, h/2,
  // ..., h/64) under the nominal model: its J_perf, rules and touchdowns at
  // each step.
  // `converged`: feasible there (for a robust run, in every scenario too),
  // which an ok result always is.
  LadderJudgement ladder;
  bool converged = false;
  std::vector<StartResult> starts;
  std::vector<std::vector<double>> samples;  // TimeSeriesRows of the best start
  double wall_time_s = 0;
  // The global stage's best feasible J_perf as it improved:
  // (evaluations, wall time s since the run began, m). Not stored.
  std::vector<std::array<double, 3>> search_progress;
};

// The scalars of a result by name (the results table's columns and
// `optimize --json` keys); NaN where not applicable.
std::vector<std::pair<std::string, double>> ResultScalars(const RunResult& r);

// {coordinate: value}, or null when `design` is empty (a run without design keys).
nlohmann::json DesignJson(const std::vector<std::pair<std::string, double>>& design);

// [{dt_s, performance_m, feasible, peak_torque_Nm, max_touchdown_speed_mps,
//   violations}, ...]: the ladder, one entry per step.
nlohmann::json LadderJson(const LadderJudgement& ladder);

nlohmann::json StartToJson(const StartResult& s);
nlohmann::json RunResultToJson(const RunResult& r, const RunSpec& spec);

}  // namespace jumpsweep
