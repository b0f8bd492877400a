// The JumpCost residuals as a Ceres cost function: one parameter block (the
// 3 x num_free free control points, rad), the layout's residuals,
// differentiated by Jets through the simulation (kJetStride partials per
// pass). `cost` stays owned by the caller and must outlive the function.
#pragma once

#include <ceres/ceres.h>

#include "engine/opt/jump_cost.h"
#include "engine/sim/simulate_jet.h"

namespace jumpsweep {

inline ceres::CostFunction* MakeCostFunction(const JumpCost* cost) {
  auto* f = new ceres::DynamicAutoDiffCostFunction<JumpCost, kJetStride>(
      const_cast<JumpCost*>(cost), ceres::DO_NOT_TAKE_OWNERSHIP);
  f->AddParameterBlock(cost->layout().num_params);
  f->SetNumResiduals(cost->layout().num_residuals);
  return f;
}

}  // namespace jumpsweep
