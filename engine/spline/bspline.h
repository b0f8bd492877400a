// Clamped B-splines with uniform interior knots (de Boor, "A Practical Guide
// to Splines", 1978; basis derivatives by Piegl & Tiller, "The NURBS Book",
// algorithm A2.3).
//
// A joint trajectory is q(t) = sum_i N_{i,p}(t) P_i, t in [0, t_final], with
// degree p (5: quintic) and n control points P_i. The knot vector repeats 0
// and t_final p+1 times and spaces the n-p-1 interior knots uniformly, so
// q(0) = P_0 and q(t_final) = P_{n-1}; repeating the first (last) three
// control points makes velocity and acceleration vanish there (Table II).
//
// The basis is evaluated in double (time is data); control points are of any
// scalar type T so that Jets carry derivatives with respect to them.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace jumpsweep {

class BSplineBasis {
 public:
  // Largest degree evaluated without heap allocation (fixed-capacity storage).
  static constexpr int kMaxDegree = 9;
  // ders of Evaluate, with inline storage: (order + 1) x (degree + 1).
  using Ders = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                             kMaxDegree + 1, kMaxDegree + 1>;

  // degree p >= 1, num_ctrl >= p + 1, t_final > 0 (s).
  BSplineBasis(int degree, int num_ctrl, double t_final);

  int degree() const { return degree_; }
  int num_ctrl() const { return num_ctrl_; }
  double t_final() const { return t_final_; }
  const std::vector<double>& knots() const { return knots_; }

  // Basis functions and their derivatives up to `order` (<= degree) at t.
  // Returns the index of the first nonzero basis function, `first`; then
  // ders(k, j) = d^k/dt^k N_{first + j}(t), k = 0..order, j = 0..degree.
  int Evaluate(double t, int order, Eigen::MatrixXd* ders) const;
  // The same into inline storage (no allocation); degree <= kMaxDegree.
  int Evaluate(double t, int order, Ders* ders) const;

  // Basis functions only (order 0; Piegl & Tiller A2.2, the same arithmetic
  // as row 0 of Evaluate): N[j] = N_{first + j}(t), j = 0..degree <= kMaxDegree.
  int BasisFunctions(double t, double* N) const;

  // Dense rows of the basis at t: row k holds d^k N_i / dt^k for all i (1/s^k).
  Eigen::MatrixXd DenseRows(double t, int order) const;

  // Control points of the derivative spline (degree p-1):
  // Q_i = p (P_{i+1} - P_i) / (u_{i+p+1} - u_{i+1}), i = 0..n-2 (units of P per s).
  template <typename T>
  std::vector<T> DerivativeControlPoints(const std::vector<T>& ctrl) const {
    std::vector<T> q(num_ctrl_ - 1);
    for (int i = 0; i + 1 < num_ctrl_; ++i) {
      const double span = knots_[i + degree_ + 1] - knots_[i + 1];
      q[i] = (ctrl[i + 1] - ctrl[i]) * (degree_ / span);
    }
    return q;
  }

  // d^order q / dt^order at t for control points `ctrl` (size num_ctrl).
  template <typename T>
  T Value(const std::vector<T>& ctrl, double t, int order = 0) const {
    return Value(ctrl.data(), t, order);
  }
  template <typename T>
  T Value(const T* ctrl, double t, int order = 0) const {
    T sum = T(0.0);
    if (order == 0 && degree_ <= kMaxDegree) {
      double N[kMaxDegree + 1];
      const int first = BasisFunctions(t, N);
      for (int j = 0; j <= degree_; ++j) sum += ctrl[first + j] * N[j];
    } else if (degree_ <= kMaxDegree) {
      Ders ders;
      const int first = Evaluate(t, order, &ders);
      for (int j = 0; j <= degree_; ++j) sum += ctrl[first + j] * ders(order, j);
    } else {
      Eigen::MatrixXd ders;
      const int first = Evaluate(t, order, &ders);
      for (int j = 0; j <= degree_; ++j) sum += ctrl[first + j] * ders(order, j);
    }
    return sum;
  }

 private:
  int FindSpan(double t) const;

  int degree_;
  int num_ctrl_;
  double t_final_;
  std::vector<double> knots_;
};

}  // namespace jumpsweep
