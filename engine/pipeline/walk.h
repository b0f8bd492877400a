// The ridge walk of a run's best global row (search.walk, MODEL.md §8,
// engine/opt/ridge_walk.h): sequential linear programming along the
// boundary of the §7 rules from the best row that the final judge accepts
// among the global stage's (and the rescue's), with the rows at the final
// judge's limits on h, h/2, h/4, h/8 and each step taken only when the final
// judge (h .. h/64) accepts it. Every point it keeps is a feasible result,
// so its row is never worse than its start.
//
// Why: the global search's winners sit on vertices of the rules (torques at
// their limits over runs of steps, the knee skimming the ground, the trunk
// at 10° at t_f), where CMA-ES's samples are almost all infeasible and its
// last thousands of evaluations gain fractions of a millimetre; the walk
// follows the active rules with their exact gradients.
#pragma once

#include <optional>
#include <vector>

#include "engine/pipeline/search_score.h"
#include "engine/result/run_result.h"

namespace jumpsweep {

// The walk's row (origin polish, index `index`), or nullopt when
// search.walk is 0, the run has design coordinates (the walk moves the
// motion only), or no row of `rows` is feasible.
std::optional<StartResult> WalkBestRow(const RunSpec& spec, const ScoreContext& context,
                                       const std::vector<StartResult>& rows, int index);

}  // namespace jumpsweep
