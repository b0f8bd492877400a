// A row of a run's search judged by the run's final judge (MODEL.md §7):
// its point re-simulated in double precision on the ladder h, h/2, ...,
// h/64 (for a robust run under every scenario too) and judged by the §7
// rules, not by the penalty; and, when it fails, its fallbacks: earlier
// points of the same row (LM iterates, a restart's earlier bests), the
// newest the final judge accepts.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/pipeline/judge.h"
#include "engine/result/run_result.h"

namespace jumpsweep {

// Projects x (3 x num_free control points) onto the joint box (the
// simulated motion is that of the projected point, see jump_cost.h).
void ClampToJointBox(const RunSpec& spec, std::vector<double>* x);

// Judges s->free_points (already clamped) at `design` by `judge` (the final
// one) and fills the row's status, value and violations. A row whose
// simulation at h fails is `failed`; one that fails only at a finer step is
// infeasible by the rule "every LCP solved".
void JudgeRow(const Judge& judge, const std::vector<double>& design, StartResult* s);

// When s's point fails the final judge: the first of `fallbacks` (newest
// first, motions of a run without design keys) that the final judge
// accepts becomes the row, and `why(i)` is appended to its message.
// Candidates are screened by a judge that stops at the first step with a
// violation (most fail at h: one simulation instead of the ladder's 127).
// Returns whether one was accepted.
bool FallBack(const RunSpec& spec, const Judge& judge,
              const std::vector<const std::vector<double>*>& fallbacks,
              const std::function<std::string(int)>& why, StartResult* s);

}  // namespace jumpsweep
