#include "engine/sim/simulate_double.h"

#include "engine/sim/simulate.h"

namespace jumpsweep {

template void Simulate<double>(const RobotModel&, const SimSettings&, const JointSplines&,
                               const double*, Trajectory<double>*);

JointSplines MakeJointSplines(const SimSettings& sim) {
  return JointSplines(sim.layout, sim.t_final_s, sim.NumSteps());
}

Trajectory<double> SimulateMotion(const RobotModel& model, const SimSettings& sim,
                                  const JointSplines& splines, const std::vector<double>& free) {
  Trajectory<double> tr;
  Simulate<double>(model, sim, splines, free.data(), &tr);
  return tr;
}

}  // namespace jumpsweep
