// Clamped quintic B-splines: derivatives, clamping, convex hull.
#include <doctest/doctest.h>

#include <random>

#include "engine/spline/bspline.h"
#include "engine/spline/joint_splines.h"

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
