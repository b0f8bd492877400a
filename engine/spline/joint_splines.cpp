#include "engine/spline/joint_splines.h"

namespace jumpsweep {

JointSplines::JointSplines(const SplineLayout& layout, double t_final_s, int num_steps)
    : layout_(layout),
      basis_(kDegree, layout.NumCtrl(), t_final_s),
      num_steps_(num_steps),
      dt_(t_final_s / num_steps) {
  for (auto& g : grid_) g.resize(num_steps + 1, layout.NumCtrl());
  for (auto& s : span_) s.resize(num_steps + 1);
  for (int k = 0; k <= num_steps; ++k) {
    // The last grid point is t_final exactly, not N * dt with rounding.
    const double t = (k == num_steps) ? t_final_s : k * dt_;
    Eigen::MatrixXd ders;
    const int first = basis_.Evaluate(t, 2, &ders);
    for (int order = 0; order < 3; ++order) {
      grid_[order].row(k).setZero();
      grid_[order].row(k).segment(first, kDegree + 1) = ders.row(order);
      span_[order][k].first = first;
      for (int j = 0; j <= kDegree; ++j) span_[order][k].w[j] = ders(order, j);
    }
  }
  const double scan = dt_ / 4;
  const double t_final = basis_.t_final();
  for (double b = scan;; b += scan) {
    if (b > t_final) b = t_final;
    ScanPoint point;
    point.t = b;
    point.row.first = basis_.BasisFunctions(b, point.row.w.data());
    scan_.push_back(point);
    if (b >= t_final) break;
  }
}

}  // namespace jumpsweep
