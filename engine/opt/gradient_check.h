// The exact (Jet) Jacobian of the JumpCost residuals against central
// differences: (r(x + step e_i) - r(x - step e_i)) / (2 step) per parameter.
// A parameter whose +-step changes the contact, engagement or torque-limit
// pattern of the simulation sits at a switch, where the residuals have a
// kink: it is listed, not compared.
#pragma once

#include <vector>

#include "engine/model/robot_model.h"
#include "engine/opt/jump_cost.h"

namespace jumpsweep {

struct GradientCheck {
  double max_relative_error = 0;   // over parameters away from switches
  int worst_parameter = -1;
  std::vector<int> switch_parameters;  // +-step changes the contact/engagement pattern
  std::vector<double> relative_error;  // per parameter (NaN at switches)
};

// Relative error per parameter: max_k |fd_k - J_k| / max(max_k |J_k|, 1e-8).
GradientCheck CheckGradient(const JumpCostParams& params, const RobotModel& model,
                            const std::vector<double>& x, double step = 1e-6);

}  // namespace jumpsweep
