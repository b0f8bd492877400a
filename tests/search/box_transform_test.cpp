// The box transform of the global search (engine/search/box_transform.h):
// every point of R^n lands in the box, the map is the identity inside and
// C^1 at the joins, FromBox inverts it, and a face is reached from a set of
// positive measure.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "engine/search/box_transform.h"

using namespace jumpsweep::search;

namespace {

// The joint limits of hip and knee (rad) and a co-design coordinate's [0, 1].
const SearchBox kBox{{-M_PI, -M_PI, 0.0}, {M_PI, 0.0, 1.0}};

double Map(int i, double y) {
  std::vector<double> v{0.0, -1.0, 0.5};
  v[i] = y;
  return ToBox(kBox, v)[i];
}

}  // namespace

TEST_CASE("the box transform maps all of R^n into the box, the identity inside") {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0, 20);
  for (int t = 0; t < 10000; ++t) {
    const std::vector<double> y{n(rng), n(rng), n(rng)};
    const auto x = ToBox(kBox, y);
    for (int i = 0; i < 3; ++i) {
      REQUIRE(x[i] >= kBox.lower[i]);
      REQUIRE(x[i] <= kBox.upper[i]);
    }
  }
  // Inside, away from the quadratic zones (0.207 rad at +-pi, 0.05 at 0, 0.1 at 1):
  CHECK(Map(0, 1.234) == 1.234);
  CHECK(Map(1, -1.5) == -1.5);
  CHECK(Map(2, 0.5) == 0.5);
}

TEST_CASE("the box transform is continuous with a continuous slope, and FromBox inverts it") {
  for (int i = 0; i < 3; ++i) {
    const double l = kBox.lower[i], u = kBox.upper[i];
    for (double y = l - 3 * (u - l); y < u + 3 * (u - l); y += 0.01237) {
      const double e = 1e-6;
      const double x0 = Map(i, y - e), x1 = Map(i, y), x2 = Map(i, y + e);
      CHECK(std::abs(x2 - x1) < 1.01 * e + 1e-12);  // slope within [-1, 1]
      // The slope's change over 2e is small (no kink): |x'' e| <= e / (2 a).
      CHECK(std::abs((x2 - x1) - (x1 - x0)) < 20 * e * e / 0.05 + 1e-12);
    }
    for (double x = l; x <= u; x += (u - l) / 97) {
      std::vector<double> v{0.0, -1.0, 0.5};
      v[i] = x;
      CHECK(ToBox(kBox, FromBox(kBox, v))[i] == doctest::Approx(x).epsilon(1e-12));
    }
  }
}

TEST_CASE("the box transform reaches a face from a neighbourhood, the clamp only from outside") {
  // The hip's upper face pi: y in [pi + b - 1e-3, pi + b + 1e-3] maps within
  // 1e-6/(4b) of it; a clamp would map only y >= pi there.
  const double b = (1 + M_PI) / 20;
  for (double y = M_PI + b - 1e-3; y <= M_PI + b + 1e-3; y += 1e-4) {
    CHECK(M_PI - Map(0, y) <= 1e-6 / (4 * b) + 1e-15);
  }
  CHECK(Map(0, M_PI + b) == doctest::Approx(M_PI));
  CHECK(Map(0, M_PI - b) == doctest::Approx(M_PI - b));  // where the quadratic zone starts
}
