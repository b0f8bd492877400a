#include "engine/spline/bspline.h"

#include <algorithm>
#include <stdexcept>

namespace jumpsweep {

BSplineBasis::BSplineBasis(int degree, int num_ctrl, double t_final)
    : degree_(degree), num_ctrl_(num_ctrl), t_final_(t_final) {
  if (degree < 1 || num_ctrl < degree + 1 || !(t_final > 0)) {
    throw std::invalid_argument("B-spline needs degree >= 1, num_ctrl >= degree + 1, t_final > 0");
  }
  // Clamped knot vector: p+1 zeros, uniform interior knots, p+1 copies of t_final.
  const int num_interior = num_ctrl - degree - 1;
  knots_.assign(degree + 1, 0.0);
  for (int i = 1; i <= num_interior; ++i) knots_.push_back(t_final * i / (num_interior + 1));
  knots_.insert(knots_.end(), degree + 1, t_final);
}

int BSplineBasis::FindSpan(double t) const {
  // Index s with knots_[s] <= t < knots_[s+1], s in [p, n-1].
  const int n = num_ctrl_ - 1;
  if (t >= knots_[n + 1]) return n;
  if (t <= knots_[degree_]) return degree_;
  auto it = std::upper_bound(knots_.begin() + degree_, knots_.begin() + n + 1, t);
  return static_cast<int>(it - knots_.begin()) - 1;
}

namespace {

// Piegl & Tiller A2.3 with the storage types as parameters: Mat is MatrixXd,
// or a matrix with inline storage of at most (kMaxDegree + 1)^2 (no allocation).
template <typename Mat, typename Vec>
int EvaluateBasis(const std::vector<double>& U, int p, int span, double t, int order, Mat* ders_out) {
  Mat ndu(p + 1, p + 1), a(2, p + 1);
  Vec left(p + 1), right(p + 1);
  ndu(0, 0) = 1.0;
  for (int j = 1; j <= p; ++j) {
    left(j) = t - U[span + 1 - j];
    right(j) = U[span + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu(j, r) = right(r + 1) + left(j - r);
      const double temp = ndu(r, j - 1) / ndu(j, r);
      ndu(r, j) = saved + right(r + 1) * temp;
      saved = left(j - r) * temp;
    }
    ndu(j, j) = saved;
  }
  Mat& ders = *ders_out;
  ders.setZero(order + 1, p + 1);
  for (int j = 0; j <= p; ++j) ders(0, j) = ndu(j, p);
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a(0, 0) = 1.0;
    for (int k = 1; k <= order; ++k) {
      double d = 0.0;
      const int rk = r - k, pk = p - k;
      if (r >= k) {
        a(s2, 0) = a(s1, 0) / ndu(pk + 1, rk);
        d = a(s2, 0) * ndu(rk, pk);
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a(s2, j) = (a(s1, j) - a(s1, j - 1)) / ndu(pk + 1, rk + j);
        d += a(s2, j) * ndu(rk + j, pk);
      }
      if (r <= pk) {
        a(s2, k) = -a(s1, k - 1) / ndu(pk + 1, r);
        d += a(s2, k) * ndu(r, pk);
      }
      ders(k, r) = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int k = 1; k <= order; ++k) {
    ders.row(k) *= factor;
    factor *= (p - k);
  }
  return span - p;
}

}  // namespace

int BSplineBasis::Evaluate(double t, int order, Eigen::MatrixXd* ders) const {
  return EvaluateBasis<Eigen::MatrixXd, Eigen::VectorXd>(knots_, degree_, FindSpan(t), t, order, ders);
}

int BSplineBasis::Evaluate(double t, int order, Ders* ders) const {
  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDegree + 1, 1>;
  if (degree_ > kMaxDegree || order > kMaxDegree) {
    throw std::invalid_argument("B-spline degree above kMaxDegree: use the MatrixXd overload");
  }
  return EvaluateBasis<Ders, Vec>(knots_, degree_, FindSpan(t), t, order, ders);
}

int BSplineBasis::BasisFunctions(double t, double* N) const {
  const int p = degree_;
  const int span = FindSpan(t);
  const auto& U = knots_;
  double left[kMaxDegree + 1], right[kMaxDegree + 1];
  N[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - U[span + 1 - j];
    right[j] = U[span + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = N[r] / (right[r + 1] + left[j - r]);
      N[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    N[j] = saved;
  }
  return span - p;
}

Eigen::MatrixXd BSplineBasis::DenseRows(double t, int order) const {
  Eigen::MatrixXd ders;
  const int first = Evaluate(t, order, &ders);
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(order + 1, num_ctrl_);
  rows.middleCols(first, degree_ + 1) = ders;
  return rows;
}

}  // namespace jumpsweep
