#include "engine/validate/resimulate.h"

#include <cmath>
#include <limits>

#include "engine/sim/simulate_double.h"
#include "engine/spec/motion_judge.h"
#include "engine/spec/run_motion.h"

namespace jumpsweep::validate {

Resimulation Resimulate(const std::string& scenario, ValidationKind kind, const RunSpec& spec,
                        const std::vector<double>& free) {
  Resimulation r;
  r.scenario = scenario;
  r.kind = kind;
  r.spec = spec;
  const MotionVerdict v = MotionJudge(spec).Judge(free);
  r.ok = v.nominal.simulated_at_h;
  r.error = v.nominal.error;
  r.summary = v.nominal.steps.front();
  r.feasible = v.feasible;
  r.violations = v.violations;
  return r;
}

StepStudy StepSizeStudy(const RunSpec& spec, const std::vector<double>& free,
                        const std::vector<int>& divisors) {
  StepStudy study;
  const StepLadder ladder(spec.sim, divisors);
  study.ladder = JudgeOnLadder(spec.Model(), ladder, spec.limits, free.data());
  for (int i = 0; i < ladder.size(); ++i) {
    const int div = ladder.divisor(i);
    Resimulation r;
    r.scenario = div == 1 ? "nominal" : "dt/" + std::to_string(div);
    r.kind = ValidationKind::kStep;
    r.spec = spec;
    r.spec.sim = ladder.sim(i);
    r.summary = study.ladder.steps[i];
    r.ok = r.summary.simulated;
    r.error = r.summary.error;
    r.feasible = r.summary.feasibility.feasible;
    r.violations = r.summary.feasibility.violations;
    study.steps.push_back(std::move(r));
  }
  return study;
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
