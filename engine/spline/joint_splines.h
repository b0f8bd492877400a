// JointSplines: the three active-joint trajectories (hip, knee, ankle) as
// clamped quintic B-splines sharing one basis (MODEL.md §5), with the basis
// pre-evaluated on the simulation grid t_k = k h, k = 0..N.
//
// Control points of joint j: clamp_start copies of q_start[j], the `free`
// decision variables, clamp_end copies of q_final[j]. Free points are stored
// joint-major: free[j * num_free + i].
//
// On the grid, a degree-p B-spline has at most p + 1 = 6 nonzero basis
// functions (those of the knot span containing t_k), so each grid row is kept
// as (first, 6 weights) as well: q^(order)(t_k) = sum_j w_j P_{first + j}, the
// same terms in the same order as the dense row (exact zeros skipped).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "engine/spline/bspline.h"

namespace jumpsweep {

struct SplineLayout {
  int num_free = 5;
  int clamp_start = 3;
  int clamp_end = 3;
  int NumCtrl() const { return clamp_start + num_free + clamp_end; }
};

class JointSplines {
 public:
  static constexpr int kDegree = 5;

  JointSplines(const SplineLayout& layout, double t_final_s, int num_steps);

  const SplineLayout& layout() const { return layout_; }
  const BSplineBasis& basis() const { return basis_; }
  int num_steps() const { return num_steps_; }
  double dt() const { return dt_; }
  // (N+1 x num_ctrl): row k is d^order N_i/dt^order at t_k.
  const Eigen::MatrixXd& Grid(int order) const { return grid_[order]; }

  // Nonzero span of a grid row: w[j] = d^order N_{first + j}/dt^order at t_k.
  struct SpanRow {
    int first = 0;
    std::array<double, kDegree + 1> w{};
  };
  const SpanRow& Span(int order, int k) const { return span_[order][k]; }

  // The basis at the quarter-step points b_1 = h/4, b_{n+1} = b_n + h/4
  // (accumulated in double, the last one clamped to t_final, as the spring's
  // engagement scan steps them): w[j] = N_{first + j}(b_n), from
  // BSplineBasis::BasisFunctions, so sum_j w_j P_{first + j} is bitwise
  // BSplineBasis::Value(P, b_n, 0).
  struct ScanPoint {
    double t = 0.0;  // b_n, s
    SpanRow row;
  };
  const std::vector<ScanPoint>& QuarterStepScan() const { return scan_; }

  // Joint j's control points written to out[0 .. NumCtrl()).
  template <typename T>
  void ControlPoints(int joint, const std::array<double, 3>& q_start, const T* free,
                     const std::array<double, 3>& q_final, T* out) const {
    int n = 0;
    for (int i = 0; i < layout_.clamp_start; ++i) out[n++] = T(q_start[joint]);
    for (int i = 0; i < layout_.num_free; ++i) out[n++] = free[joint * layout_.num_free + i];
    for (int i = 0; i < layout_.clamp_end; ++i) out[n++] = T(q_final[joint]);
  }

  // All control points of joint j (size NumCtrl()).
  template <typename T>
  std::vector<T> ControlPoints(int joint, const std::array<double, 3>& q_start,
                               const T* free, const std::array<double, 3>& q_final) const {
    std::vector<T> ctrl;
    ctrl.reserve(layout_.NumCtrl());
    for (int i = 0; i < layout_.clamp_start; ++i) ctrl.push_back(T(q_start[joint]));
    for (int i = 0; i < layout_.num_free; ++i) ctrl.push_back(free[joint * layout_.num_free + i]);
    for (int i = 0; i < layout_.clamp_end; ++i) ctrl.push_back(T(q_final[joint]));
    return ctrl;
  }

  // d^order q / dt^order at grid time t_k for control points ctrl.
  template <typename T>
  T AtStep(const std::vector<T>& ctrl, int k, int order) const {
    return AtStep(ctrl.data(), k, order);
  }
  template <typename T>
  T AtStep(const T* ctrl, int k, int order) const {
    const SpanRow& row = span_[order][k];
    const T* P = ctrl + row.first;
    T sum = T(0.0);
    for (int j = 0; j <= kDegree; ++j) {
      if (row.w[j] != 0.0) sum += P[j] * row.w[j];
    }
    return sum;
  }

 private:
  SplineLayout layout_;
  BSplineBasis basis_;
  int num_steps_;
  double dt_;
  std::array<Eigen::MatrixXd, 3> grid_;
  std::array<std::vector<SpanRow>, 3> span_;
  std::vector<ScanPoint> scan_;
};

}  // namespace jumpsweep
