#include "engine/validate/motor_limits.h"

namespace jumpsweep::validate {

std::array<TorqueRange, 3> MotorTorqueRange(const RunSpec& spec, const std::array<double, 3>& qdot) {
  const FeasibilityLimits lim = spec.limits;
  const Motors judged = lim.motors.Scaled(lim.limit_slack);
  std::array<TorqueRange, 3> out;
  for (int j = 0; j < 3; ++j) {
    const TorqueBounds<double> b = jumpsweep::TorqueRange(judged, j, qdot[j]);
    out[j] = {b.lower, b.upper};
  }
  return out;
}

}  // namespace jumpsweep::validate
