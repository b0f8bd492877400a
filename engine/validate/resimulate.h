// Re-simulation of a stored optimum under changed settings: a finer time
// step (step-size convergence) or perturbed model parameters (robustness).
// The motion is the run's own: its free control points, replayed with the
// same splines (continuous in time, so a finer grid samples the same q_a(t)).
// Each is judged by the run's own judge (engine/sim/step_ladder.h, MODEL.md
// §7): a scenario on the full step ladder, a step by its own rules, and the
// step study as a whole by the ladder's verdict (feasible at every step,
// J_perf within limits.step_drift).
#pragma once

#include <string>
#include <vector>

#include "engine/result/validation_rows.h"
#include "engine/spec/robust.h"
#include "engine/spec/run_spec.h"
#include "engine/sim/step_ladder.h"
#include "engine/sim/summary.h"

namespace jumpsweep::validate {

// One re-simulation of the run's motion.
struct Resimulation {
  std::string scenario;   // "nominal", "dt/2", "friction=0.4", "mass.trunk+5%", ...
  ValidationKind kind = ValidationKind::kStep;  // a time step, or a model parameter (kRobust)
  RunSpec spec;           // the settings simulated
  bool ok = false;        // the simulation ran to t_f (every LCP solved)
  std::string error;      // why not
  MotionSummary summary;  // what the motion achieved there (at spec.sim.dt_s), and §7 there
  bool feasible = false;  // the verdict: a scenario's on its full ladder; a step's at its step
  std::vector<std::string> violations;  // the verdict's sentences
};

// `free` (3 x num_free, rad) under `spec`, judged on the full step ladder.
Resimulation Resimulate(const std::string& scenario, ValidationKind kind, const RunSpec& spec,
                        const std::vector<double>& free);

// The motion at h / d for each divisor d (h = spec.sim.dt_s; 1 first, named
// "nominal", d named "dt/d"), each judged at its own step, and the ladder's
// verdict over them all.
struct StepStudy {
  std::vector<Resimulation> steps;
  LadderJudgement ladder;
};
StepStudy StepSizeStudy(const RunSpec& spec, const std::vector<double>& free,
                        const std::vector<int>& divisors = FullLadder());

// Observed order of convergence of a first-order quantity J(h) from J(h),
// J(h/2), J(h/4): with J(h) = J* + C h^p + o(h^p),
//   (J(h) - J(h/2)) / (J(h/2) - J(h/4)) = 2^p,
// so p = log2 of that ratio. NaN when the ratio is not positive (the
// differences change sign or vanish: not in the asymptotic range).
double ObservedOrder(double j_h, double j_h2, double j_h4);

// The scenarios (friction, link masses, spring) are those of
// engine/spec/robust.h, shared with the robust objective.

// The worst case over robustness re-simulations.
struct WorstCase {
  std::string scenario;         // the scenario with the lowest performance
  double performance_m = 0;     // its performance, m
  int scenarios = 0, infeasible = 0, failed = 0;
  bool all_feasible = true;     // every scenario feasible by §7 (and simulated)
};
WorstCase WorstOf(const std::vector<Resimulation>& robust);

}  // namespace jumpsweep::validate
