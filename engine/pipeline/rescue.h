// The rescue of a run's global stage (search.rescue, MODEL.md §8): the
// search ranks candidates at h and h/8 with tightened limits, and its best
// point can still fail the final judge (h .. h/64, the limits themselves)
// by a hair: a trunk 10.0001° at h/2, a toe landing 0.12 mm/s at h/32. The
// restart's earlier bests (the fallbacks) are often further from the vertex
// it converged to and fail too, and then a run has no feasible row. The
// rescue runs CMA-ES from that best point with a small step, ranked by the
// final judge itself (RankMotion: feasible first, then J_perf, the graded
// violation with the run's penalty), and its best candidate is a row.
#pragma once

#include <optional>

#include "engine/pipeline/optimize.h"
#include "engine/pipeline/search_score.h"
#include "engine/search/global_search.h"

namespace jumpsweep {

// The rescue's population and step (rad for control points; a co-design
// coordinate's normalized unit).
inline constexpr int kRescuePopulation = 12;
inline constexpr double kRescueSigma = 0.001;

// When the global stage's best point was feasible at the search's ladder
// and `rows` (the global stage's, one per restart in restart order) show
// that the final judge rejected it (its row is not ok, or fell back to an
// earlier point): spec.search.rescue evaluations of CMA-ES from it (fewer
// if CMA-ES stops), each generation's candidates judged through `run` (in
// turn when it is empty), and the row of its best candidate (origin
// rescue, at `index`). Otherwise, or with search.rescue 0, nullopt. A
// function of the spec and the search.
std::optional<StartResult> Rescue(const RunSpec& spec, const ScoreContext& context,
                                  const search::GlobalSearchResult& global,
                                  const std::vector<StartResult>& rows, const StartRunner& run,
                                  int index);

}  // namespace jumpsweep
