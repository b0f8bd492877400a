#include "engine/opt/gradient_check.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "engine/opt/cost_function.h"
#include "engine/sim/simulate_double.h"

namespace jumpsweep {

GradientCheck CheckGradient(const JumpCostParams& cost_params, const RobotModel& model,
                            const std::vector<double>& x, double step) {
  const JointSplines splines = MakeJointSplines(cost_params.sim);
  const JumpCost cost(cost_params, model, splines);
  std::unique_ptr<ceres::CostFunction> f(MakeCostFunction(&cost));
  const int n = cost.layout().num_params, m = cost.layout().num_residuals;
  std::vector<double> r(m), J(static_cast<size_t>(m) * n);
  const double* params[] = {x.data()};
  double* jac[] = {J.data()};
  GradientCheck g;
  g.relative_error.assign(n, std::numeric_limits<double>::quiet_NaN());
  if (!f->Evaluate(params, r.data(), jac)) {
    g.max_relative_error = std::numeric_limits<double>::infinity();
    return g;
  }
  auto signature = [&](const std::vector<double>& p) {
    const Trajectory<double> tr = SimulateMotion(model, cost_params.sim, splines, p);
    std::vector<int> sig;
    for (int k = 0; k < tr.num_steps; ++k) {
      sig.push_back((tr.impulse[k](0) > 0) + 2 * (tr.impulse[k](2) > 0) + 4 * tr.spring_engaged[k]);
      for (int j = 0; j < 3; ++j) {  // torque-limit activity switches the penalty's kink
        const double omega = 0.5 * (tr.v[k](3 + j) + tr.v[k + 1](3 + j));
        const TorqueBounds<double> b = TorqueRange(cost_params.motors, j, omega);
        sig.push_back((tr.tau[k](j) > b.upper) + 2 * (tr.tau[k](j) < b.lower) + 4 * (omega > 0) +
                      8 * (omega < 0));
      }
    }
    return sig;
  };
  const auto sig0 = signature(x);
  for (int i = 0; i < n; ++i) {
    std::vector<double> xp = x, xm = x, rp(m), rm(m);
    xp[i] += step;
    xm[i] -= step;
    const double* pp[] = {xp.data()};
    const double* pm[] = {xm.data()};
    if (signature(xp) != sig0 || signature(xm) != sig0 || !f->Evaluate(pp, rp.data(), nullptr) ||
        !f->Evaluate(pm, rm.data(), nullptr)) {
      g.switch_parameters.push_back(i);
      continue;
    }
    double num = 0, den = 0;
    for (int k = 0; k < m; ++k) {
      const double fd = (rp[k] - rm[k]) / (2 * step);
      const double an = J[static_cast<size_t>(k) * n + i];
      num = std::max(num, std::abs(fd - an));
      den = std::max(den, std::abs(an));
    }
    g.relative_error[i] = num / std::max(den, 1e-8);
    if (g.relative_error[i] > g.max_relative_error) {
      g.max_relative_error = g.relative_error[i];
      g.worst_parameter = i;
    }
  }
  return g;
}

}  // namespace jumpsweep
