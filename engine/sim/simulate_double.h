// Double-precision simulation of a run's motion (the Jet instantiation lives
// with the optimizer, in engine/opt/).
#pragma once

#include <vector>

#include "engine/model/robot_model.h"
#include "engine/sim/sim_settings.h"
#include "engine/sim/trajectory.h"
#include "engine/spline/joint_splines.h"

namespace jumpsweep {

JointSplines MakeJointSplines(const SimSettings& sim);

// Simulate<double> (engine/sim/simulate.h), instantiated once, in simulate_double.cpp.
template <typename T>
void Simulate(const RobotModel& model, const SimSettings& settings, const JointSplines& splines,
              const T* free, Trajectory<T>* out);
extern template void Simulate<double>(const RobotModel&, const SimSettings&, const JointSplines&,
                                      const double*, Trajectory<double>*);

// Simulates `free` (3 x sim.layout.num_free, joint-major). The run-level
// overload (a RunSpec) is in engine/spec/run_motion.h.
Trajectory<double> SimulateMotion(const RobotModel& model, const SimSettings& sim,
                                  const JointSplines& splines, const std::vector<double>& free);

}  // namespace jumpsweep
