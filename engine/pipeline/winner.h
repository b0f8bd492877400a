// A run's winner among its rows (MODEL.md §7): the best J_perf among
// feasible rows (ties: lowest index); with no feasible row the run is
// `infeasible` and reports the least violating row; with none that
// simulates, `failed`.
#pragma once

#include <vector>

#include "engine/result/run_result.h"
#include "engine/spec/run_spec.h"

namespace jumpsweep {

// The plain run a row was judged as: the spec at the row's design values
// (the spec itself when it has no design keys; the nominal design for a
// row that holds none).
RunSpec RowSpec(const RunSpec& spec, const StartResult& row);

// Picks the winner among `starts` (row i is start i) and fills the run's
// summary and samples.
RunResult CombineStarts(const RunSpec& spec, std::vector<StartResult> starts);

// Fills r's winner fields (points, design, worst case, the nominal summary
// and samples) from its row r->starts[r->best_start].
void FillWinner(const RunSpec& spec, RunResult* r);

}  // namespace jumpsweep
