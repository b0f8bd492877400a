#include "engine/validate/resimulate.h"

#include <cmath>
#include <limits>

#include "engine/sim/simulate_double.h"
#include "engine/spec/run_motion.h"

namespace jumpsweep::validate {

Resimulation Resimulate(const std::string& scenario, const std::string& kind, const RunSpec& spec,
                        const std::vector<double>& free) {
  Resimulation r;
  r.scenario = scenario;
  r.kind = kind;
  r.spec = spec;
  const RobotModel model = spec.Model();
  const Trajectory<double> tr = SimulateMotion(model, spec.sim, MakeJointSplines(spec.sim), free);
  r.ok = tr.ok;
  r.error = tr.error;
  r.summary = Summarize(spec, model, tr);
  return r;
}

std::vector<Resimulation> StepSizeStudy(const RunSpec& spec, const std::vector<double>& free,
                                        const std::vector<int>& divisors) {
  std::vector<Resimulation> out;
  for (int div : divisors) {
    RunSpec s = spec;
    s.sim.dt_s = spec.sim.dt_s / div;  // t_f / (h / d) = d N: still an integer
    out.push_back(Resimulate(div == 1 ? "nominal" : "dt/" + std::to_string(div), "step", s, free));
  }
  return out;
}

double ObservedOrder(double j_h, double j_h2, double j_h4) {
  const double ratio = (j_h - j_h2) / (j_h2 - j_h4);
  if (!(ratio > 0) || !std::isfinite(ratio)) return std::numeric_limits<double>::quiet_NaN();
  return std::log2(ratio);
}

WorstCase WorstOf(const std::vector<Resimulation>& robust) {
  WorstCase w;
  w.performance_m = std::numeric_limits<double>::infinity();
  for (const Resimulation& r : robust) {
    ++w.scenarios;
    if (!r.ok) ++w.failed;
    else if (!r.summary.feasibility.feasible) ++w.infeasible;
    if (r.ok && r.summary.performance < w.performance_m) {
      w.performance_m = r.summary.performance;
      w.scenario = r.scenario;
    }
  }
  w.all_feasible = w.infeasible == 0 && w.failed == 0;
  if (w.scenario.empty()) w.performance_m = std::numeric_limits<double>::quiet_NaN();
  return w;
}

}  // namespace jumpsweep::validate
