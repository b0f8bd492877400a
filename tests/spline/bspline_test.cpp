// Clamped quintic B-splines: derivatives, clamping, convex hull.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "engine/spline/bspline.h"
#include "engine/spline/joint_splines.h"
#include "engine/spline/speed_peaks.h"

using jumpsweep::BSplineBasis;

namespace {
std::vector<double> RandomCtrl(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-2, 2);
  std::vector<double> c(n);
  for (auto& x : c) x = u(rng);
  return c;
}
}  // namespace

TEST_CASE("B-spline derivatives match central differences") {
  std::mt19937 rng(1);
  for (int n : {6, 8, 11, 16}) {
    BSplineBasis basis(5, n, 0.5);
    const auto ctrl = RandomCtrl(rng, n);
    for (double t = 0.013; t < 0.49; t += 0.037) {
      // Central difference error: truncation h^2 |q'''| / 6 plus round-off
      // ~1e-16 |q| / h. At h = 1e-6 s the worst error here (relative, as the
      // check below measures it) is 1.4e-8 (n = 16, the shortest knot spans):
      // truncation-bound, it falls 100x per 10x smaller h down to 1e-6 s and
      // round-off takes over below 1e-7 s. The tolerance 1e-5 leaves 700x
      // margin; a wrong basis derivative is off by O(1).
      const double h = 1e-6;
      for (int order = 1; order <= 2; ++order) {
        const double fd =
            (basis.Value(ctrl, t + h, order - 1) - basis.Value(ctrl, t - h, order - 1)) / (2 * h);
        const double an = basis.Value(ctrl, t, order);
        CHECK(an == doctest::Approx(fd).epsilon(1e-5).scale(std::abs(an) + 1.0));
      }
    }
  }
}

TEST_CASE("basis is a partition of unity and clamping zeroes end derivatives") {
  jumpsweep::SplineLayout layout;  // 3 + 5 + 3
  jumpsweep::JointSplines splines(layout, 0.5, 100);
  std::mt19937 rng(2);
  const auto free = RandomCtrl(rng, 15);
  const auto ctrl = splines.ControlPoints<double>(1, {0.3, -2.0, 0.8}, free.data(), {0.1, -0.2, -1.0});
  for (int k = 0; k <= 100; ++k) CHECK(splines.Grid(0).row(k).sum() == doctest::Approx(1.0));
  CHECK(splines.AtStep(ctrl, 0, 0) == doctest::Approx(-2.0));
  CHECK(splines.AtStep(ctrl, 100, 0) == doctest::Approx(-0.2));
  for (int order = 1; order <= 2; ++order) {
    CHECK(std::abs(splines.AtStep(ctrl, 0, order)) < 1e-9);
    CHECK(std::abs(splines.AtStep(ctrl, 100, order)) < 1e-9);
  }
  // Interior: not clamped, so some velocity.
  CHECK(std::abs(splines.AtStep(ctrl, 50, 1)) > 1e-3);
}

TEST_CASE("convex hull bounds the curve and derivative control points bound the velocity") {
  std::mt19937 rng(3);
  BSplineBasis basis(5, 11, 0.5);
  for (int trial = 0; trial < 50; ++trial) {
    const auto ctrl = RandomCtrl(rng, 11);
    const double lo = *std::min_element(ctrl.begin(), ctrl.end());
    const double hi = *std::max_element(ctrl.begin(), ctrl.end());
    const auto dq = basis.DerivativeControlPoints(ctrl);
    const double dlo = *std::min_element(dq.begin(), dq.end());
    const double dhi = *std::max_element(dq.begin(), dq.end());
    for (double t = 0; t <= 0.5; t += 0.001) {
      const double x = basis.Value(ctrl, t), xd = basis.Value(ctrl, t, 1);
      CHECK(x >= lo - 1e-12);
      CHECK(x <= hi + 1e-12);
      CHECK(xd >= dlo - 1e-9);
      CHECK(xd <= dhi + 1e-9);
    }
  }
}

TEST_CASE("speed critical times: the knots and every root of qddot, to rounding, for degrees 3..9") {
  std::mt19937 rng(7);
  for (int p = 3; p <= BSplineBasis::kMaxDegree; ++p) {
    for (int trial = 0; trial < 20; ++trial) {
      const int n = p + 1 + trial % 7;
      BSplineBasis basis(p, n, 0.5);
      const auto ctrl = RandomCtrl(rng, n);
      const std::vector<double> times = jumpsweep::SpeedCriticalTimes(basis, ctrl.data());
      CHECK(std::is_sorted(times.begin(), times.end()));
      CHECK(static_cast<int>(times.size()) <= jumpsweep::MaxSpeedCriticalTimes(basis));
      // qddot's scale on this spline (1/s^2): its largest |value| on a grid.
      double scale = 0;
      for (int k = 0; k <= 5000; ++k) scale = std::max(scale, std::abs(basis.Value(ctrl, 0.5 * k / 5000, 2)));
      const std::vector<double>& U = basis.knots();
      for (double t : times) {
        const bool knot = std::find(U.begin(), U.end(), t) != U.end();
        // An interior root: qddot(t) vanishes to rounding of its Taylor sum.
        if (!knot) CHECK(std::abs(basis.Value(ctrl, t, 2)) <= 1e-9 * scale);
      }
      // No extremum of qdot is missed: between two neighbouring critical
      // times qddot keeps its sign (sampled 200 times, ends excluded).
      for (size_t i = 0; i + 1 < times.size(); ++i) {
        int sign = 0;
        bool kept = true;
        for (int k = 1; k < 200; ++k) {
          const double v = basis.Value(ctrl, times[i] + (times[i + 1] - times[i]) * k / 200, 2);
          if (std::abs(v) <= 1e-9 * scale) continue;
          const int s = v > 0 ? 1 : -1;
          if (sign != 0 && s != sign) kept = false;
          sign = s;
        }
        CHECK(kept);
      }
    }
  }
}
