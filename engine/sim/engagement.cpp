#include "engine/sim/engagement.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jumpsweep {

std::optional<double> FindEngagementTime(const BSplineBasis& basis,
                                         const std::vector<double>& knee_ctrl,
                                         double theta0_rad, double grid_dt_s) {
  return FindEngagementTime(basis, knee_ctrl.data(), theta0_rad, grid_dt_s);
}

namespace {

// The root search of engagement.h; scan_value(n, b) = q(b) at the n-th scan
// point b (n = 0, 1, ...), the points b = h/4, b + h/4, ... of the loop below.
template <typename ScanValue>
std::optional<double> FindRoot(const BSplineBasis& basis, const double* knee_ctrl,
                               double theta0_rad, double grid_dt_s, const ScanValue& scan_value) {
  auto f = [&](double t) { return basis.Value(knee_ctrl, t, 0) - theta0_rad; };
  if (f(0.0) >= 0.0) return 0.0;
  const double t_final = basis.t_final();
  // Bracket: scan at a quarter of the step (a crossing and re-crossing inside
  // h/4 would need knee accelerations far beyond any feasible motion).
  const double scan = grid_dt_s / 4;
  // Convex hull: on the knot span [u_s, u_s+1) q(t) is a convex combination
  // of P_{s-p..s}, so f < 0 there when all of those are below theta0 (with a
  // margin far above the round-off of the basis sum). Before t_safe, the
  // start of the first span that may reach theta0, f(b) < 0 without
  // evaluating it; the scan points b themselves are unchanged.
  const int p = basis.degree(), n_ctrl = basis.num_ctrl();
  const std::vector<double>& U = basis.knots();
  double p_max_abs = 0.0;
  for (int i = 0; i < n_ctrl; ++i) p_max_abs = std::max(p_max_abs, std::abs(knee_ctrl[i]));
  const double margin = 1e-9 * (1.0 + p_max_abs);
  double t_safe = std::numeric_limits<double>::infinity();
  for (int s = p; s < n_ctrl; ++s) {
    double span_max = knee_ctrl[s - p];
    for (int i = s - p + 1; i <= s; ++i) span_max = std::max(span_max, knee_ctrl[i]);
    if (span_max >= theta0_rad - margin) {
      t_safe = U[s];
      break;
    }
  }
  double a = 0.0;
  int n = 0;
  for (double b = scan;; b += scan, ++n) {
    if (b > t_final) b = t_final;
    const double fb = b < t_safe ? -1.0 : scan_value(n, b) - theta0_rad;
    if (fb >= 0.0) {
      // Safeguarded Newton on [a, b] with f(a) < 0 <= f(b).
      double t = b;
      for (int it = 0; it < 100 && b - a > 1e-13; ++it) {
        const double ft = f(t);
        if (ft >= 0.0) b = t; else a = t;
        const double d = basis.Value(knee_ctrl, t, 1);
        double next = (d > 0.0) ? t - ft / d : 0.5 * (a + b);
        if (!(next > a && next < b)) next = 0.5 * (a + b);
        if (std::abs(next - t) < 1e-15) break;
        t = next;
      }
      return f(t) >= 0.0 ? t : b;
    }
    if (b >= t_final) return std::nullopt;
    a = b;
  }
}

}  // namespace

std::optional<double> FindEngagementTime(const BSplineBasis& basis, const double* knee_ctrl,
                                         double theta0_rad, double grid_dt_s) {
  return FindRoot(basis, knee_ctrl, theta0_rad, grid_dt_s,
                  [&](int, double b) { return basis.Value(knee_ctrl, b, 0); });
}

std::optional<double> FindEngagementTime(const JointSplines& splines, const double* knee_ctrl,
                                         double theta0_rad) {
  const BSplineBasis& basis = splines.basis();
  const auto& table = splines.QuarterStepScan();
  return FindRoot(basis, knee_ctrl, theta0_rad, splines.dt(), [&](int n, double b) {
    if (n >= static_cast<int>(table.size()) || table[n].t != b) return basis.Value(knee_ctrl, b, 0);
    // sum_j N_j(b) P_{first + j} from 0 in j order: BSplineBasis::Value's sum.
    const JointSplines::SpanRow& row = table[n].row;
    double sum = 0.0;
    for (int j = 0; j <= JointSplines::kDegree; ++j) sum += knee_ctrl[row.first + j] * row.w[j];
    return sum;
  });
}

}  // namespace jumpsweep
