// The rows of a run that start from one point (MODEL.md §5-§7): a local LM
// start from an initial guess, the LM polish of a candidate (a global
// restart's best, a stored or cross-seeded motion), and the replay of a
// motion as it is. Each LM row is solved on the run's penalty problem
// (engine/opt/lm_solve.h) and its last point judged by the run's final
// judge; when that point fails, the newest LM iterate the judge accepts is
// the row (row_judge.h). None throws: a numerical failure is a `failed` row.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/opt/gradient_check.h"
#include "engine/opt/jump_cost.h"
#include "engine/result/run_result.h"
#include "engine/spec/run_spec.h"

namespace jumpsweep {

// Perturbation amplitude of starts >= 3 (rad, uniform, clipped to the limits).
inline constexpr double kStartPerturbationRad = 0.3;

// Seed of the perturbed starts: a hash of the run's canonical JSON without
// `starts` (so start i is the same whatever the start count), xor `seed`.
uint64_t StartSeed(const RunSpec& spec);

// The cost's share of a run: task, simulation, weights and limits (the
// limits tightened by search.margin: the LM solves at h only).
JumpCostParams JumpCostParamsOf(const RunSpec& spec);

// LM (with `stages` continuation stages) from x on the plain run `spec`,
// then judged by a fresh double simulation; `s` carries the row's index,
// origin and guess.
StartResult LocalSolve(const RunSpec& spec, std::vector<double> x, StartResult s, int stages);

// One LM start from guess `index` (MakeStart; start 0 from spec.free_points
// when set), spec.solver.continuation_stages stages.
StartResult OptimizeStart(const RunSpec& spec, int index);

// LM polish (one stage: the candidate is already near feasible, a relaxed
// first stage would walk it away from the limits it rides) of the motion x
// at `design` (one value per design coordinate, NominalDesign(spec) or a
// candidate's; none for a run without design keys), which LM holds fixed:
// Jets do not run through the model's parameters, and the engagement angle
// moves an event (a switch).
StartResult PolishCandidate(const RunSpec& spec, const std::vector<double>& x, int index,
                            const std::string& what, const std::vector<double>& design);

// x (clamped free points) simulated and judged as is at `design`, no
// optimization.
StartResult ReplayCandidate(const RunSpec& spec, const std::vector<double>& x, int index,
                            const std::vector<double>& design);

// The cost's exact Jacobian against central differences at x (opt/).
GradientCheck CheckGradient(const RunSpec& spec, const std::vector<double>& x, double step = 1e-6);

}  // namespace jumpsweep
