#include "engine/spline/speed_peaks.h"

#include <algorithm>
#include <cmath>

namespace jumpsweep {
namespace {

// c[0] + c[1] s + ... + c[d] s^d.
double Poly(const std::vector<double>& c, double s) {
  double v = 0;
  for (size_t i = c.size(); i-- > 0;) v = v * s + c[i];
  return v;
}

// The real roots of the polynomial c (degree c.size() - 1) in the open
// interval (0, L), in increasing order: its derivative's roots split (0, L)
// into pieces on which c is monotone, and each piece whose ends differ in
// sign holds exactly one root, found by bisection (60 halvings: below the
// spacing of doubles on a span of 0.1 s).
void RootsIn(const std::vector<double>& c, double L, std::vector<double>* out) {
  int d = static_cast<int>(c.size()) - 1;
  while (d > 0 && c[d] == 0.0) --d;
  if (d <= 0) return;  // constant: no isolated roots
  if (d == 1) {
    const double s = -c[0] / c[1];
    if (s > 0 && s < L) out->push_back(s);
    return;
  }
  std::vector<double> dc(d);
  for (int i = 1; i <= d; ++i) dc[i - 1] = i * c[i];
  std::vector<double> ends{0.0};
  RootsIn(dc, L, &ends);
  ends.push_back(L);
  const std::vector<double> p(c.begin(), c.begin() + d + 1);
  for (size_t i = 0; i + 1 < ends.size(); ++i) {
    double a = ends[i], b = ends[i + 1];
    double fa = Poly(p, a), fb = Poly(p, b);
    if (fa == 0.0) {
      if (a > 0) out->push_back(a);
      continue;
    }
    if (fa * fb > 0 || fb == 0.0) continue;  // no sign change (a root at b is the next piece's)
    for (int it = 0; it < 60 && b - a > 0; ++it) {
      const double m = 0.5 * (a + b);
      const double fm = Poly(p, m);
      if (fm == 0.0) {
        a = b = m;
        break;
      }
      if ((fm < 0) == (fa < 0)) {
        a = m, fa = fm;
      } else {
        b = m;
      }
    }
    const double r = 0.5 * (a + b);
    if (r > 0 && r < L) out->push_back(r);
  }
}

}  // namespace

std::vector<double> SpeedCriticalTimes(const BSplineBasis& basis, const double* ctrl) {
  const int p = basis.degree();
  const std::vector<double>& U = basis.knots();
  std::vector<double> times;
  // Distinct knots u_p .. u_n (the span boundaries), n = num_ctrl - 1.
  const int n = basis.num_ctrl() - 1;
  for (int s = p; s <= n; ++s) {
    const double a = U[s], b = U[s + 1];
    times.push_back(a);
    if (!(b > a) || p < 3) continue;
    // Taylor coefficients of qddot at a: q^(m+2)(a) / m!, from the basis
    // derivatives on this span (Evaluate at a lies in the span [a, b)).
    BSplineBasis::Ders ders;
    const int first = basis.Evaluate(a, p, &ders);
    std::vector<double> c(p - 1);
    double factorial = 1;
    for (int m = 0; m <= p - 2; ++m) {
      if (m > 0) factorial *= m;
      double v = 0;
      for (int j = 0; j <= p; ++j) v += ctrl[first + j] * ders(m + 2, j);
      c[m] = v / factorial;
    }
    std::vector<double> roots;
    RootsIn(c, b - a, &roots);
    for (double r : roots) times.push_back(a + r);
  }
  times.push_back(U[n + 1]);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

int MaxSpeedCriticalTimes(const BSplineBasis& basis) {
  const int spans = basis.num_ctrl() - basis.degree();
  return spans + 1 + spans * std::max(basis.degree() - 2, 0);
}

SpeedPeak MaxSpeed(const BSplineBasis& basis, const double* ctrl) {
  SpeedPeak peak;
  for (double t : SpeedCriticalTimes(basis, ctrl)) {
    const double v = basis.Value(ctrl, t, 1);
    if (std::abs(v) > std::abs(peak.velocity)) peak = {t, v};
  }
  return peak;
}

}  // namespace jumpsweep
