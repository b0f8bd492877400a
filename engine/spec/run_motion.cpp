#include "engine/spec/run_motion.h"

namespace jumpsweep {

Trajectory<double> SimulateMotion(const RunSpec& spec, const std::vector<double>& free) {
  return SimulateMotion(spec.Model(), spec.sim, MakeJointSplines(spec.sim), free);
}

MotionSummary Summarize(const RunSpec& spec, const RobotModel& model, const Trajectory<double>& tr,
                        bool describe) {
  return Summarize(spec.limits, model, tr, describe);
}

}  // namespace jumpsweep
