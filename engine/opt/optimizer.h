// Multi-start trajectory optimization of one run (MODEL.md §5-§7).
//
// A run's search, every step a row of its `starts`:
//   1. global: restarted CMA-ES on the double simulation (engine/search/),
//      one row per restart (search.evaluations simulations in all);
//   2. local: `starts` Ceres Levenberg-Marquardt solves of the JumpCost
//      penalty problem from the initial guesses (MODEL.md §5);
//   3. polish: LM from the search.polish best distinct global candidates.
// Every row's final point is re-simulated in double precision and judged by
// the §7 rules (not by the penalty); for a run with a robust objective, under
// the nominal model and each of its scenarios, by the worst case. LM solves
// the nominal model's penalty problem only: the robust judge then keeps or
// rejects what it finds. The run's value is the best J_perf
// among feasible rows (ties: lowest index); with no feasible row the run is
// `infeasible` and reports the least violating row; with none that
// simulates, `failed`. Deterministic: the same for any thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "engine/opt/jump_cost.h"
#include "engine/result/run_result.h"
#include "engine/spec/run_spec.h"

namespace jumpsweep {

// Perturbation amplitude of starts >= 3 (rad, uniform, clipped to the limits).
inline constexpr double kStartPerturbationRad = 0.3;

// Seed of the perturbed starts: a hash of the run's canonical JSON without
// `starts` (so start i is the same whatever the start count), xor `seed`.
uint64_t StartSeed(const RunSpec& spec);

// The cost's share of a run: task, simulation, weights and limits.
JumpCostParams JumpCostParamsOf(const RunSpec& spec);

// One LM start from guess `index` (MakeStart), never throwing: a numerical
// failure is a `failed` StartResult.
StartResult OptimizeStart(const RunSpec& spec, int index);

// LM (with `stages` continuation stages) from x, then judged by a fresh
// double simulation; `s` carries the row's index, origin and guess.
StartResult LocalSolve(const RunSpec& spec, std::vector<double> x, StartResult s, int stages);

// LM polish (one stage) of a global-stage candidate. Co-design: the motion
// is polished at the design values `design` (default: the spec's nominal
// design), which LM holds fixed: Jets do not run through the model's
// parameters, and the engagement angle moves an event (a switch).
StartResult PolishCandidate(const RunSpec& spec, const std::vector<double>& x, int index,
                            const std::string& what, const std::vector<double>& design = {});

// x (clamped free points) simulated and judged as is, no optimization (at
// `design`, default the nominal design, for a co-design run).
StartResult ReplayCandidate(const RunSpec& spec, const std::vector<double>& x, int index,
                            const std::vector<double>& design = {});

// The plain run a row was judged as: the spec at the row's design values
// (the spec itself when it has no design).
RunSpec RowSpec(const RunSpec& spec, const StartResult& row);

// Picks the winner among `starts` and fills the run's summary and samples.
RunResult CombineStarts(const RunSpec& spec, std::vector<StartResult> starts);

// Fills r's winner fields (points, design, worst case, the nominal summary
// and samples) from its row r->starts[r->best_start].
void FillWinner(const RunSpec& spec, RunResult* r);

// All starts. `for_each_start(n, fn)` runs fn(0..n-1), e.g. in parallel; by
// default sequentially. The result does not depend on how they are run.
using StartRunner = std::function<void(int, const std::function<void(int)>&)>;

// A stored motion offered to a run as a start (MODEL.md §8, "Stored
// motions"): the winner of a compatible run of the database (same group:
// engine/crossseed/stored_starts.h).
struct StoredStart {
  std::string run_key;              // the donor run
  std::vector<double> free_points;  // its winning control points, rad
};
// At most this many best feasible stored replays are LM-polished.
inline constexpr int kStoredPolish = 2;

// `stored`: replayed as rows of origin "stored" (judged by the run's own
// final judge), and the kStoredPolish best feasible ones polished.
RunResult Optimize(const RunSpec& spec, const StartRunner& for_each_start = {},
                   const std::vector<StoredStart>& stored = {});

// Exact (Jet) Jacobian of the residuals against central differences at x.
struct GradientCheck {
  double max_relative_error = 0;   // over parameters away from switches
  int worst_parameter = -1;
  std::vector<int> switch_parameters;  // +-step changes the contact/engagement pattern
  std::vector<double> relative_error;  // per parameter (NaN at switches)
};
GradientCheck CheckGradient(const RunSpec& spec, const std::vector<double>& x, double step = 1e-6);

}  // namespace jumpsweep
