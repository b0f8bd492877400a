// Re-simulation of a stored optimum under changed settings: a finer time
// step (step-size convergence) or perturbed model parameters (robustness).
// The motion is the run's own: its free control points, replayed with the
// same splines (continuous in time, so a finer grid samples the same q_a(t)).
// Each re-simulation is judged by MODEL.md §7 (Summarize) under its own
// settings.
#pragma once

#include <string>
#include <vector>

#include "engine/spec/robust.h"
#include "engine/spec/run_spec.h"
#include "engine/sim/summary.h"

namespace jumpsweep::validate {

// One re-simulation of the run's motion.
struct Resimulation {
  std::string scenario;   // "nominal", "dt/2", "friction=0.4", "mass.trunk+5%", ...
  std::string kind;       // "step" (time step) or "robust" (model parameter)
  RunSpec spec;           // the settings simulated
  bool ok = false;        // the simulation ran to t_f (every LCP solved)
  std::string error;      // why not
  MotionSummary summary;  // what the motion achieved there, and §7
};

// Simulates `free` (3 x num_free, rad) with `spec` and summarizes it.
Resimulation Resimulate(const std::string& scenario, const std::string& kind, const RunSpec& spec,
                        const std::vector<double>& free);

// The motion at h, h/2, h/4, ... (h = spec.sim.dt_s, one entry per divisor;
// divisor 1 is "nominal", d is "dt/d").
std::vector<Resimulation> StepSizeStudy(const RunSpec& spec, const std::vector<double>& free,
                                        const std::vector<int>& divisors = {1, 2, 4});

// Observed order of convergence of a first-order quantity J(h) from J(h),
// J(h/2), J(h/4): with J(h) = J* + C h^p + o(h^p),
//   (J(h) - J(h/2)) / (J(h/2) - J(h/4)) = 2^p,
// so p = log2 of that ratio. NaN when the ratio is not positive (the
// differences change sign or vanish: not in the asymptotic range).
double ObservedOrder(double j_h, double j_h2, double j_h4);

// Richardson's estimate of J* from J(h) and J(h/2) for order p = 1: 2 J(h/2) - J(h).
inline double RichardsonLimit(double j_h, double j_h2) { return 2 * j_h2 - j_h; }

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
