#include "engine/validate/motor_limits.h"

namespace jumpsweep::validate {

std::array<TorqueRange, 3> MotorTorqueRange(const RunSpec& spec, const std::array<double, 3>& qdot) {
  (void)qdot;  // the box does not depend on the joint rates
  const FeasibilityLimits lim = LimitsOf(spec);
  const double bound = lim.limit_slack * lim.torque_Nm;  // N m
  return {TorqueRange{-bound, bound}, TorqueRange{-bound, bound}, TorqueRange{-bound, bound}};
}

}  // namespace jumpsweep::validate
