// The torque a motor can deliver: the range a torque-limited servo of the
// MuJoCo replay is clamped to (MODEL.md §11).
//
// Today the box of MODEL.md §7: |tau_j| <= limit_slack x limits.torque
// (1.01 x 20 = 20.2 N m by default) at any joint velocity, the torque the
// engine's own feasibility rule accepts. A motor model whose range depends
// on the joint's velocity (a torque-speed curve) belongs here: the replay
// asks for the range at every MuJoCo step with MuJoCo's own joint rates.
#pragma once

#include <array>

#include "engine/spec/run_spec.h"

namespace jumpsweep::validate {

struct TorqueRange {
  double lo = 0, hi = 0;  // lo <= tau <= hi, N m
};

// The range of each active joint (hip, knee, ankle) at joint rates qdot (rad/s).
std::array<TorqueRange, 3> MotorTorqueRange(const RunSpec& spec, const std::array<double, 3>& qdot);

}  // namespace jumpsweep::validate
