// Spring engagement (MODEL.md §3): the first time t* at which the knee,
// extending, reaches theta0, found on the knee's spline in continuous time.
//
// t* is located in double (bracketing on the step grid, then safeguarded
// Newton/bisection to 1e-13 s). For a Jet spline its derivative follows from
// the implicit function theorem, dt*/dP = -(dq_knee/dP)(t*) / qdot_knee(t*),
// which one Newton step in T at the double root reproduces exactly.
#pragma once

#include <optional>
#include <vector>

#include "engine/common/scalar.h"
#include "engine/spline/bspline.h"
#include "engine/spline/joint_splines.h"

namespace jumpsweep {

// Root in double of q(t) = theta0 on [0, t_final] with q crossing upward;
// 0 if q(0) >= theta0; nullopt if the knee never reaches theta0.
std::optional<double> FindEngagementTime(const BSplineBasis& basis,
                                         const std::vector<double>& knee_ctrl,
                                         double theta0_rad, double grid_dt_s);
// The same for knee_ctrl[0 .. basis.num_ctrl()).
std::optional<double> FindEngagementTime(const BSplineBasis& basis, const double* knee_ctrl,
                                         double theta0_rad, double grid_dt_s);
// The same on splines.basis() with grid_dt_s = splines.dt(), the scan points'
// basis read from splines.QuarterStepScan() (bitwise the same root).
std::optional<double> FindEngagementTime(const JointSplines& splines, const double* knee_ctrl,
                                         double theta0_rad);

template <typename T>
std::vector<double> ValuesOf(const std::vector<T>& x) {
  std::vector<double> out(x.size());
  for (size_t i = 0; i < x.size(); ++i) out[i] = ScalarValue(x[i]);
  return out;
}

// t* in T, given the double root t_star. q(0) >= theta0 gives t* = 0 exactly.
template <typename T>
T EngagementTimeT(const BSplineBasis& basis, const T* knee_ctrl, double theta0_rad,
                  double t_star) {
  if (t_star == 0.0) return T(0.0);
  const T f = basis.Value(knee_ctrl, t_star, 0) - T(theta0_rad);
  const T fdot = basis.Value(knee_ctrl, t_star, 1);
  return T(t_star) - f / fdot;
}

// q_j(t) for T-valued t = t0 + delta, delta with a zero value part: the
// first-order expansion q_j(t0) + qdot_j(t0) delta is exact for derivatives.
template <typename T>
T SplineAtTime(const BSplineBasis& basis, const T* ctrl, double t0, const T& t) {
  return basis.Value(ctrl, t0, 0) + basis.Value(ctrl, t0, 1) * (t - T(t0));
}

template <typename T>
T EngagementTimeT(const BSplineBasis& basis, const std::vector<T>& knee_ctrl, double theta0_rad,
                  double t_star) {
  return EngagementTimeT(basis, knee_ctrl.data(), theta0_rad, t_star);
}
template <typename T>
T SplineAtTime(const BSplineBasis& basis, const std::vector<T>& ctrl, double t0, const T& t) {
  return SplineAtTime(basis, ctrl.data(), t0, t);
}

}  // namespace jumpsweep
