#include "engine/pipeline/judge.h"

namespace jumpsweep {

Judge::Judge(const RunSpec& spec, std::vector<int> divisors, double stop_above, JudgeMargins margins)
    : judge_(spec, std::move(divisors), stop_above, margins), spec_(spec), design_(DesignCoordinates(spec)) {}

MotionVerdict Judge::operator()(const double* points, const std::vector<double>& design,
                                bool describe, const LadderJudgement* nominal_at_h) const {
  // The one place a design changes the judgement: the design's own model
  // (its spring, its masses, its leg); the motion and the limits are the
  // run's. A plain or robust run keeps the judge's own models.
  if (design_.empty()) return judge_.Judge(points, describe, nullptr, nominal_at_h);
  const RobotModel model = DesignedSpec(spec_, design).Model();
  return judge_.Judge(points, describe, &model, nominal_at_h);
}

}  // namespace jumpsweep
