#include "engine/search/initial_guess.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace jumpsweep {

InitialGuess InitialGuessByName(const std::string& name) {
  if (name == "linear") return InitialGuess::kLinear;
  if (name == "hold-extend") return InitialGuess::kHoldExtend;
  if (name == "sequenced") return InitialGuess::kSequenced;
  throw std::invalid_argument("unknown initial guess '" + name +
                              "' (expected linear, hold-extend or sequenced)");
}

const char* InitialGuessName(InitialGuess g) {
  switch (g) {
    case InitialGuess::kLinear: return "linear";
    case InitialGuess::kHoldExtend: return "hold-extend";
    case InitialGuess::kSequenced: return "sequenced";
  }
  return "?";
}

std::vector<double> MakeInitialGuess(InitialGuess g, const SplineLayout& layout,
                                     const std::array<double, 3>& q0,
                                     const std::array<double, 3>& qf) {
  const int F = layout.num_free;
  std::vector<double> x(3 * F);
  for (int j = 0; j < 3; ++j) {
    // Index of the first free point at q_final (step guesses).
    int switch_at = F / 2;
    if (g == InitialGuess::kSequenced) switch_at = (j == 2) ? std::max(F - 2, 1) : std::max(F / 4, 0);
    for (int i = 0; i < F; ++i) {
      double s;
      if (g == InitialGuess::kLinear) {
        s = (i + 1.0) / (F + 1.0);
      } else {
        s = i >= switch_at ? 1.0 : 0.0;
      }
      x[j * F + i] = q0[j] + s * (qf[j] - q0[j]);
    }
  }
  return x;
}

std::vector<double> CountermovementGuess(const RobotModel& model, const SplineLayout& layout,
                                         const std::array<double, 3>& q0,
                                         const std::array<double, 3>& qf) {
  // x(a) = FlatFootComOffset at (pi, -pi, a) - x(q_start): bisection on a
  // sign change over the ankle's range, scanned in 64 steps.
  const double target = FlatFootComOffset(model, q0);
  const auto gap = [&](double a) {
    return FlatFootComOffset(model, {kJointUpper[0], kJointLower[1], a}) - target;
  };
  double ankle = q0[2];
  const int kScan = 64;
  double best = INFINITY;
  for (int i = 0; i < kScan; ++i) {
    double lo = kJointLower[2] + (kJointUpper[2] - kJointLower[2]) * i / kScan;
    double hi = kJointLower[2] + (kJointUpper[2] - kJointLower[2]) * (i + 1) / kScan;
    if ((gap(lo) > 0) == (gap(hi) > 0)) continue;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      ((gap(mid) > 0) == (gap(lo) > 0) ? lo : hi) = mid;
    }
    const double a = 0.5 * (lo + hi);
    // Of several roots, the one nearest q_start's ankle.
    if (std::abs(a - q0[2]) < best) best = std::abs(a - q0[2]), ankle = a;
  }
  std::vector<double> x = MakeInitialGuess(InitialGuess::kHoldExtend, layout, q0, qf);
  const int F = layout.num_free;
  const std::array<double, 3> squat{kJointUpper[0], kJointLower[1], ankle};
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < F / 2; ++i) x[j * F + i] = squat[j];
  }
  return x;
}

std::vector<double> MakeStart(int index, uint64_t seed, double amplitude_rad,
                              const SplineLayout& layout, const std::array<double, 3>& q0,
                              const std::array<double, 3>& qf) {
  std::vector<double> x = MakeInitialGuess(static_cast<InitialGuess>(index % 3), layout, q0, qf);
  if (index < 3) return x;
  // mt19937_64 is fully specified by the standard, so the stream is the same
  // on every platform; map its raw output to [-1, 1) ourselves.
  std::mt19937_64 rng(seed ^ (0x9E3779B97F4A7C15ull * static_cast<uint64_t>(index + 1)));
  const auto &lo = kJointLower, &hi = kJointUpper;
  const int F = layout.num_free;
  for (size_t i = 0; i < x.size(); ++i) {
    const double u = (rng() >> 11) * (1.0 / 9007199254740992.0) * 2.0 - 1.0;
    const int j = static_cast<int>(i) / F;
    x[i] = std::clamp(x[i] + amplitude_rad * u, lo[j], hi[j]);
  }
  return x;
}

}  // namespace jumpsweep
