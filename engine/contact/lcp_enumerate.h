// Fallback LCP solver by enumeration of complementary bases, for the small
// contact LCPs (N = 8: 256 bases) on which Lemke's method ends on a singular
// or ill-conditioned basis (the Stewart-Trinkle LCP is degenerate at sticking
// contacts, where p+ and p- rows differ only through beta).
//
// For each subset S of {0..N-1} (z_i basic for i in S, w_i otherwise), solve
// B x = q with B.col(i) = -M.col(i) for i in S, e_i otherwise; accept x >= -tol.
// The accepted basis with the best-conditioned LU wins. As in lcp.h, the
// solution is then recomputed in T arithmetic from that basis, so Jets carry
// the implicit-function derivatives of the chosen basis.
#pragma once

#include <Eigen/Dense>

#include "engine/common/scalar.h"
#include "engine/common/small_dense.h"
#include "engine/contact/lcp.h"

namespace jumpsweep::contact {

template <typename T, int N>
LcpInfo SolveLcpByEnumeration(const Eigen::Matrix<T, N, N>& M, const Eigen::Matrix<T, N, 1>& q,
                              Eigen::Matrix<T, N, 1>* z, Eigen::Matrix<T, N, 1>* w,
                              const LcpOptions& options = {}) {
  static_assert(N <= 12, "enumeration is for small LCPs only");
  using MatD = Eigen::Matrix<double, N, N>;
  using VecD = Eigen::Matrix<double, N, 1>;
  MatD Md;
  VecD qd;
  for (int i = 0; i < N; ++i) {
    qd(i) = ScalarValue(q(i));
    for (int j = 0; j < N; ++j) Md(i, j) = ScalarValue(M(i, j));
  }
  const double scale = 1.0 + qd.cwiseAbs().maxCoeff();
  int best_mask = -1;
  double best_quality = 0.0;  // min |U_ii| / max |U_ii| of the basis LU
  for (int mask = 0; mask < (1 << N); ++mask) {
    MatD B = MatD::Identity();
    for (int i = 0; i < N; ++i) {
      if (mask & (1 << i)) B.col(i) = -Md.col(i);
    }
    const dense::PartialPivLu<N> lu(B);  // Eigen's PartialPivLU arithmetic
    const VecD d = lu.AbsPivots();
    const double quality = d.minCoeff() / d.maxCoeff();
    if (!(quality > 1e-13) || quality <= best_quality) continue;
    const VecD x = lu.Solve(qd);
    if (x.minCoeff() >= -options.check_tolerance * scale) {
      best_mask = mask;
      best_quality = quality;
    }
  }
  LcpInfo info;
  info.pivots = 1 << N;
  if (best_mask < 0) {
    info.status = LcpStatus::kRayTermination;
    return info;
  }
  Eigen::Matrix<T, N, N> B = Eigen::Matrix<T, N, N>::Identity();
  for (int i = 0; i < N; ++i) {
    if (best_mask & (1 << i)) B.col(i) = -M.col(i);
  }
  const Eigen::Matrix<T, N, 1> x = Eigen::PartialPivLU<Eigen::Matrix<T, N, N>>(B).solve(q);
  z->setZero();
  w->setZero();
  for (int i = 0; i < N; ++i) {
    if (best_mask & (1 << i)) (*z)(i) = x(i); else (*w)(i) = x(i);
  }
  // The same post-solve check as Lemke's.
  lcp_internal::CheckSolution<T, N>(Md, qd, *z, *w, options, &info);
  return info;
}

}  // namespace jumpsweep::contact
