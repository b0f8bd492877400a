#include "engine/spec/motion_judge.h"

#include "engine/spec/robust.h"

namespace jumpsweep {

namespace {

FeasibilityLimits Tightened(FeasibilityLimits l, const JudgeMargins& m) {
  const double f = 1.0 - m.limits;
  l.motors = l.motors.Scaled(f);
  l.velocity_radps *= f;
  l.trunk_angle_deg *= f;
  l.penetration_m *= f;
  l.touchdown_speed_mps *= 1.0 - m.touchdown;
  l.touchdown_zone_m /= f * (1.0 - m.touchdown);
  l.step_drift *= 1.0 - m.drift;
  return l;
}

}  // namespace

JudgeMargins SearchMargins(const RunSpec& spec) {
  return {spec.search.margin, spec.search.touchdown_margin, spec.search.drift_margin};
}

MotionJudge::MotionJudge(const RunSpec& spec, std::vector<int> divisors, double stop_above,
                         JudgeMargins margins)
    : limits_(Tightened(spec.limits, margins)),
      stop_above_(stop_above),
      nominal_{"nominal", spec.Model(), StepLadder(spec.sim, divisors)} {
  for (const auto& [name, rs] : RobustSpecs(spec)) {
    scenarios_.push_back({name, rs.Model(), StepLadder(rs.sim, divisors)});
  }
}

MotionVerdict MotionJudge::Judge(const double* free, bool describe, const RobotModel* model,
                                 const LadderJudgement* nominal_at_h) const {
  MotionVerdict v;
  v.nominal = JudgeOnLadder(model ? *model : nominal_.model, nominal_.ladder, limits_, free, describe,
                            nullptr, stop_above_, nominal_at_h);
  v.feasible = v.nominal.feasible;
  v.performance = v.nominal.performance;
  v.violation = v.nominal.violation;
  v.simulated = v.nominal.simulated;
  v.error = v.nominal.error;
  if (describe) v.violations = v.nominal.violations;
  if (!scenarios_.empty()) {
    v.nominal_performance = v.performance;
    v.worst_scenario = "nominal";
  }
  for (const Case& c : scenarios_) {
    const LadderJudgement j =
        JudgeOnLadder(c.model, c.ladder, limits_, free, describe, nullptr, stop_above_);
    if (j.performance < v.performance) {
      v.performance = j.performance;
      v.worst_scenario = c.name;
    }
    v.feasible = v.feasible && j.feasible;
    v.violation += j.violation;
    if (!j.simulated && v.simulated) {
      v.simulated = false;
      v.error = c.name + ": " + j.error;
    }
    for (const std::string& s : j.violations) v.violations.push_back(c.name + ": " + s);
  }
  return v;
}

}  // namespace jumpsweep
