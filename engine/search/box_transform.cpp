#include "engine/search/box_transform.h"

#include <algorithm>
#include <cmath>

namespace jumpsweep::search {
namespace {

struct Margins {
  double a, b;  // the quadratic zones' widths at the lower and upper face
};

Margins MarginsOf(double l, double u) {
  const double half = 0.5 * (u - l);
  return {std::min(half, (1 + std::abs(l)) / 20), std::min(half, (1 + std::abs(u)) / 20)};
}

double ToFace(double l, double u, double y) {
  if (!(u > l)) return l;  // a degenerate coordinate
  const auto [a, b] = MarginsOf(l, u);
  const double lo = l - a, period = 2 * (u - l + a + b);
  double s = std::fmod(y - lo, period);
  if (s < 0) s += period;
  if (s > 0.5 * period) s = period - s;  // the periodic reflection
  const double z = lo + s;               // in [l - a, u + b]
  if (z < l + a) return l + (z - lo) * (z - lo) / (4 * a);
  if (z > u - b) return u - (z - (u + b)) * (z - (u + b)) / (4 * b);
  return z;
}

double FromFace(double l, double u, double x) {
  if (!(u > l)) return l;
  const auto [a, b] = MarginsOf(l, u);
  x = std::clamp(x, l, u);
  if (x < l + a) return l - a + std::sqrt(4 * a * (x - l));
  if (x > u - b) return u + b - std::sqrt(4 * b * (u - x));
  return x;
}

}  // namespace

std::vector<double> ToBox(const SearchBox& box, const std::vector<double>& y) {
  std::vector<double> x(y.size());
  for (size_t i = 0; i < y.size(); ++i) x[i] = ToFace(box.lower[i], box.upper[i], y[i]);
  return x;
}

std::vector<double> FromBox(const SearchBox& box, const std::vector<double>& x) {
  std::vector<double> y(x.size());
  for (size_t i = 0; i < x.size(); ++i) y[i] = FromFace(box.lower[i], box.upper[i], x[i]);
  return y;
}

}  // namespace jumpsweep::search
