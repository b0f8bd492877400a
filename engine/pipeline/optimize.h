// Multi-start trajectory optimization of one run (MODEL.md §5-§8): the run
// pipeline. A function of the spec (and the stored motions offered to it)
// alone: no database, the same for any thread count.
//
// A run's search, every step a row of its `starts`:
//   1. global: restarted CMA-ES on the double simulation (engine/search/,
//      ranked by search_score.h), one row per restart (search.evaluations
//      simulations in all);
//      When the final judge rejects the global stage's best point, the
//      rescue (rescue.h): CMA-ES from it, ranked by the final judge, a row;
//   2. local: `starts` Ceres Levenberg-Marquardt solves of the JumpCost
//      penalty problem from the initial guesses (engine/opt/, MODEL.md §5),
//      at the nominal design of a co-design run;
//   3. polish: LM from the search.polish best distinct global candidates;
//   4. stored: the motions offered to the run, replayed, and the
//      kStoredPolish best feasible ones polished.
// Every row's final point is re-simulated in double precision and judged by
// the run's Judge on the final ladder (row_judge.h: the §7 rules, not the
// penalty; for a robust run, under the nominal model and each of its
// scenarios, by the worst case). LM solves the nominal model's penalty
// problem only: the robust judge then keeps or rejects what it finds. The
// run's value and winner: winner.h.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/pipeline/local_solve.h"
#include "engine/pipeline/winner.h"
#include "engine/result/run_result.h"
#include "engine/spec/run_spec.h"

namespace jumpsweep {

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
// final judge, at its nominal design), and the kStoredPolish best feasible
// ones polished.
RunResult Optimize(const RunSpec& spec, const StartRunner& for_each_start = {},
                   const std::vector<StoredStart>& stored = {});

}  // namespace jumpsweep
