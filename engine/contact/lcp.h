// Lemke's complementary pivoting algorithm for the linear complementarity
// problem LCP(q, M): find z, w in R^N with
//
//   w = M z + q,   z >= 0,   w >= 0,   z^T w = 0.
//
// References: C. E. Lemke, "Bimatrix equilibrium points and mathematical
// programming", Management Science 11 (1965); R. W. Cottle, J.-S. Pang,
// R. E. Stone, "The Linear Complementarity Problem" (1992), §4.4 (Lemke's
// method), with lexicographic degeneracy resolution as in the same chapter.
//
// Method. With an artificial variable z0 >= 0 and covering vector d = 1 the
// augmented system is
//
//   I w - M z - d z0 = q.
//
// Start from the basis {w} (basis matrix B = I). If q >= 0 then z = 0, w = q
// solves the LCP. Otherwise z0 enters and w_r with r = argmin q_r leaves, which
// makes the basic solution x_B = B^{-1} q feasible. From then on the entering
// variable is always the complement of the variable that just left; the
// leaving variable is chosen by the minimum ratio test over rows with
// (B^{-1} a)_i > 0. The algorithm stops when z0 leaves the basis (the basis is
// then complementary: one of z_i, w_i per index i), or when no row blocks the
// entering column (ray termination: Lemke found no solution; for
// copositive-plus M, e.g. PSD, this certifies that none exists; for a
// P-matrix it cannot happen, the solution exists and is unique).
//
// Degeneracy (ties in the ratio test) is resolved lexicographically: among
// tied rows pick the lexicographic minimum of the rows of [B^{-1} q, B^{-1}]
// divided by the pivot-column entry. This is Lemke with the symbolic
// perturbation q + (eps, eps^2, ..., eps^N) and cannot cycle (in exact
// arithmetic; ties are detected with ratio_tie_tolerance). A tie that
// includes z0's row is resolved in favour of z0 (terminates immediately with
// z0 = 0, which is still a solution).
//
// Scalar types. T is double or ceres::Jet. All discrete decisions run on a
// double copy of (M, q) through ScalarValue(). Once the complementary basis is
// known, the solution is recomputed in T arithmetic from the basis system
//
//   B x = q,   B.col(i) = e_i (w_i basic)  or  -M.col(i) (z_i basic),
//
// so z_i = x_i where z_i is basic, w_i = x_i where w_i is basic, and the
// non-basic variables are exactly zero. Where the basis is locally constant
// (nondegenerate solution) this yields the exact derivatives of (z, w) with
// respect to (M, q) by the implicit function theorem. At a degenerate solution
// (z_i = w_i = 0 for some i) the map is only directionally differentiable and
// the returned derivative is that of the chosen basis.
//
// Post-solve check (on double values, with w_chk = M z + q recomputed):
//   s     = 1 + max|q| + max|M| * max|z|        (magnitude of terms in w)
//   tol_w = check_tolerance * s,  tol_z = check_tolerance * (1 + max|z|)
//   min z >= -tol_z,  min w_chk >= -tol_w,  |M z + q - w|_inf <= tol_w,
//   max_i |z_i w_chk_i| <= tol_w * (1 + max|z|).
// A failed check is reported as kCheckFailed (z, w are still written, for
// diagnosis). On kRayTermination, kMaxPivots and kSingularBasis, z and w are
// set to NaN, so a failure can never pass for a solution. Basic variables at
// a degenerate zero may come back as tiny negatives (>= -tol); they are not
// clamped, so that their derivatives are kept.
//
// Warm start (double only, LcpWarmStart). Consecutive time steps mostly have
// the same contact state, i.e. the same complementary basis. Given the basis
// of a previous solve, SolveLcp first solves B x = q with it (the same LU and
// the same singular-basis test as after Lemke) and accepts it, without
// pivoting, when every basic variable is exactly nonnegative (x >= 0, no
// tolerance) and the post-solve check passes. Then (z, w) is a complementary
// solution of LCP(q, M) up to the round-off of the solve. Where the solution
// is unique and nondegenerate (every basic x_i > 0) Lemke ends on the same
// basis, and the result is bitwise the one of a cold solve (x depends on the
// basis only, through B's columns in pair order). Otherwise, at a degenerate
// contact (some basic x_i = 0, so two complementary bases describe the same
// solution), the accepted basis may differ from Lemke's; the solution is the
// same in exact arithmetic and differs in the last bits. If the warm basis is
// rejected, Lemke runs from B = I as without a warm start; on kSolved the
// basis found is stored for the next call. For T = Jet the warm basis is
// never tried (the derivatives follow Lemke's own basis choice), so at such a
// degenerate step a Jet's value part and the warm-started double solve may
// differ in the last bits.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "engine/common/scalar.h"
#include "engine/common/small_dense.h"

namespace jumpsweep::contact {

struct LcpOptions {
  int max_pivots = 200;                // Lemke iterations before giving up
  double pivot_tolerance = 1e-12;      // pivot-column entries <= this (absolute) never block
  double check_tolerance = 1e-9;       // relative tolerance of the post-solve check
  double ratio_tie_tolerance = 1e-12;  // relative gap under which two ratios tie
};

enum class LcpStatus { kSolved, kRayTermination, kMaxPivots, kSingularBasis, kCheckFailed };

inline const char* LcpStatusName(LcpStatus status) {
  switch (status) {
    case LcpStatus::kSolved:
      return "solved";
    case LcpStatus::kRayTermination:
      return "ray_termination";
    case LcpStatus::kMaxPivots:
      return "max_pivots";
    case LcpStatus::kSingularBasis:
      return "singular_basis";
    case LcpStatus::kCheckFailed:
      return "check_failed";
  }
  return "unknown";
}

struct LcpInfo {
  LcpStatus status = LcpStatus::kSolved;
  int pivots = 0;              // number of Lemke pivots performed
  double complementarity = 0;  // max_i |z_i (M z + q)_i|
  double min_z = 0;            // min_i z_i
  double min_w = 0;            // min_i (M z + q)_i
};

// A complementary basis carried between solves: z_basic(k) says that z_k (else
// w_k) is basic. valid = false: no basis yet (solve cold).
template <int N>
struct LcpWarmStart {
  bool valid = false;
  Eigen::Matrix<bool, N, 1> z_basic;
};

namespace lcp_internal {

// Among rows i in `candidate` (a mask), the lexicographic minimum of
// V.row(i) / divisor(i), where V = [x_B, B^{-1}]. Ties in a column (relative gap
// below tie_tol) are broken by the next column. If row `prefer` (z0's row)
// ties for the minimum ratio itself (column 0), it wins. Returns -1 if empty.
template <int N>
using Tableau = Eigen::Matrix<double, N, N + 1>;  // [x_B, B^{-1}]

template <int N>
int LexMinRatioRow(const Tableau<N>& V,
                   const Eigen::Matrix<double, N, 1>& divisor, Eigen::Matrix<bool, N, 1> candidate,
                   int prefer, double tie_tol) {
  double ratio[N];  // V(i, col) / divisor(i), one division per candidate and column
  for (int col = 0; col <= N; ++col) {
    double best = 0;
    int count = 0;
    for (int i = 0; i < N; ++i) {
      if (!candidate(i)) continue;
      const double r = V(i, col) / divisor(i);
      ratio[i] = r;
      if (count == 0 || r < best) best = r;
      ++count;
    }
    if (count == 0) return -1;
    int last = -1;
    count = 0;
    const double gap = tie_tol * (1.0 + std::abs(best));
    for (int i = 0; i < N; ++i) {
      if (!candidate(i)) continue;
      if (ratio[i] - best > gap) {
        candidate(i) = false;
      } else {
        last = i;
        ++count;
      }
    }
    if (count == 1) return last;
    if (col == 0 && prefer >= 0 && candidate(prefer)) return prefer;
  }
  // Rows of B^{-1} are linearly independent, so this is reached only through
  // round-off; any remaining candidate is acceptable.
  for (int i = 0; i < N; ++i) {
    if (candidate(i)) return i;
  }
  return -1;
}

// The post-solve check of the header comment, on double values; sets the
// diagnostics and the status (kSolved or kCheckFailed) of `info`.
template <typename T, int N>
void CheckSolution(const Eigen::Matrix<double, N, N>& Md, const Eigen::Matrix<double, N, 1>& qd,
                   const Eigen::Matrix<T, N, 1>& z, const Eigen::Matrix<T, N, 1>& w,
                   const LcpOptions& options, LcpInfo* info) {
  using VecD = Eigen::Matrix<double, N, 1>;
  VecD zd, wd;
  for (int i = 0; i < N; ++i) {
    zd(i) = ScalarValue(z(i));
    wd(i) = ScalarValue(w(i));
  }
  // w_chk = M z + q; each row summed from 0 in column order (Eigen's gemv).
  VecD w_chk;
  for (int i = 0; i < N; ++i) {
    double acc = 0.0;
    for (int j = 0; j < N; ++j) acc += Md(i, j) * zd(j);
    w_chk(i) = acc + qd(i);
  }
  const double z_max = zd.cwiseAbs().maxCoeff();
  const double tol_w =
      options.check_tolerance * (1.0 + qd.cwiseAbs().maxCoeff() + Md.cwiseAbs().maxCoeff() * z_max);
  const double tol_z = options.check_tolerance * (1.0 + z_max);
  info->min_z = zd.minCoeff();
  info->min_w = w_chk.minCoeff();
  info->complementarity = zd.cwiseProduct(w_chk).cwiseAbs().maxCoeff();
  const double residual = (w_chk - wd).cwiseAbs().maxCoeff();
  const bool ok = info->min_z >= -tol_z && info->min_w >= -tol_w && residual <= tol_w &&
                  info->complementarity <= tol_w * (1.0 + z_max);
  info->status = ok ? LcpStatus::kSolved : LcpStatus::kCheckFailed;
}

}  // namespace lcp_internal

template <typename T, int N>
LcpInfo SolveLcp(const Eigen::Matrix<T, N, N>& M, const Eigen::Matrix<T, N, 1>& q,
                 Eigen::Matrix<T, N, 1>* z, Eigen::Matrix<T, N, 1>* w,
                 const LcpOptions& options = {}, LcpWarmStart<N>* warm = nullptr) {
  static_assert(N > 0, "SolveLcp needs a fixed positive size");
  using MatD = Eigen::Matrix<double, N, N>;
  using VecD = Eigen::Matrix<double, N, 1>;
  // Variable numbering: w_i -> i, z_i -> N + i, z0 -> 2N.
  constexpr int kZ0 = 2 * N;
  constexpr double kSingularRelTol = 1e3 * Eigen::NumTraits<double>::epsilon();

  MatD Md;
  VecD qd;
  for (int i = 0; i < N; ++i) {
    qd(i) = ScalarValue(q(i));
    for (int j = 0; j < N; ++j) Md(i, j) = ScalarValue(M(i, j));
  }

  LcpInfo info;
  const auto fail = [&](LcpStatus status) {
    z->setConstant(T(std::numeric_limits<double>::quiet_NaN()));
    w->setConstant(T(std::numeric_limits<double>::quiet_NaN()));
    info.status = status;
    return info;
  };
  Eigen::Matrix<int, N, 1> basis;  // basis(i): variable basic in row i
  for (int i = 0; i < N; ++i) basis(i) = i;

  // Warm start: the previous complementary basis, accepted when it is
  // exactly feasible and passes the post-solve check (header comment).
  if constexpr (std::is_same_v<T, double>) {
    if (warm != nullptr && warm->valid && qd.minCoeff() < 0) {
      MatD Bd = MatD::Identity();
      for (int k = 0; k < N; ++k) {
        if (warm->z_basic(k)) Bd.col(k) = -Md.col(k);
      }
      const dense::PartialPivLu<N> lu_d(Bd);
      const VecD u_diag = lu_d.AbsPivots();
      if (u_diag.minCoeff() > kSingularRelTol * u_diag.maxCoeff()) {
        const VecD x = lu_d.Solve(q);
        if (x.minCoeff() >= 0.0) {
          for (int k = 0; k < N; ++k) {
            (*z)(k) = warm->z_basic(k) ? x(k) : 0.0;
            (*w)(k) = warm->z_basic(k) ? 0.0 : x(k);
          }
          lcp_internal::CheckSolution<T, N>(Md, qd, *z, *w, options, &info);
          if (info.status == LcpStatus::kSolved) return info;
          info = LcpInfo{};
        }
      }
    }
  }

  if (warm != nullptr) warm->valid = false;  // until a cold solve succeeds

  if (qd.minCoeff() < 0) {
    // Tableau V = [x_B, B^{-1}], starting from B = I, x_B = q.
    lcp_internal::Tableau<N> V;
    V.col(0) = qd;
    V.template rightCols<N>().setIdentity();
    const VecD ones = VecD::Ones();
    Eigen::Matrix<bool, N, 1> all;
    all.setConstant(true);

    // First pivot: z0 enters at the smallest value making q + d z0 >= 0, i.e.
    // the leaving row is the (lexicographic) minimum of q_i / d_i.
    int row = lcp_internal::LexMinRatioRow<N>(V, ones, all, -1, options.ratio_tie_tolerance);
    int entering = kZ0;
    VecD column = -ones;  // B^{-1} a for a = -d, with B = I
    for (;;) {
      if (info.pivots >= options.max_pivots) return fail(LcpStatus::kMaxPivots);
      // Pivot on (row, column): V_row /= column_row; V_i -= column_i V_row
      // (i != row), done column by column with the multiplier of row `row`
      // set to 0, which leaves V_row unchanged up to the sign of a zero (no
      // decision of the ratio test sees the sign of a zero).
      V.row(row) /= column(row);
      VecD multiplier = column;
      multiplier(row) = 0.0;
      for (int c = 0; c <= N; ++c) V.col(c) -= multiplier * V(row, c);
      const int leaving = basis(row);
      basis(row) = entering;
      ++info.pivots;
      if (leaving == kZ0) break;

      // The complement of the leaving variable enters; its column a is e_i
      // for w_i and -M.col(i) for z_i.
      entering = leaving < N ? leaving + N : leaving - N;
      const int k = entering % N;
      // B^{-1} a: column k of B^{-1} = V(:, 1 + k), or -B^{-1} M.col(k), each
      // row summed from 0 in column order (Eigen's gemv order), skipping the
      // zeros of M.col(k) (they change at most the sign of a zero).
      if (entering < N) {
        column = V.col(1 + k);
      } else {
        VecD acc = VecD::Zero();
        for (int j = 0; j < N; ++j) {
          const double m_jk = Md(j, k);
          if (m_jk != 0.0) acc += V.col(1 + j) * m_jk;
        }
        column = -acc;
      }
      // Minimum ratio test over rows that block the increase (column_i > 0).
      Eigen::Matrix<bool, N, 1> blocking;
      int z0_row = -1;
      for (int i = 0; i < N; ++i) {
        blocking(i) = column(i) > options.pivot_tolerance;
        if (basis(i) == kZ0) z0_row = i;
      }
      row =
          lcp_internal::LexMinRatioRow<N>(V, column, blocking, z0_row, options.ratio_tie_tolerance);
      if (row < 0) return fail(LcpStatus::kRayTermination);
    }
  }

  // Complementary basis known: solve B x = q. Column k of B belongs to the
  // basic member of the pair (w_k, z_k): e_k for w_k, -M.col(k) for z_k.
  MatD Bd = MatD::Identity();
  for (int k = 0; k < N; ++k) {
    if (basis(k) >= N) Bd.col(basis(k) - N) = -Md.col(basis(k) - N);
  }
  // Singular basis: a pivot of the LU factors (diagonal of U) negligible next
  // to the largest one. Cheaper than an rcond estimate, adequate for N <= 8.
  const dense::PartialPivLu<N> lu_d(Bd);  // Eigen's PartialPivLU arithmetic, fixed-size loops
  const VecD u_diag = lu_d.AbsPivots();
  if (!(u_diag.minCoeff() > kSingularRelTol * u_diag.maxCoeff())) {
    return fail(LcpStatus::kSingularBasis);
  }
  Eigen::Matrix<T, N, 1> x;
  if constexpr (std::is_same_v<T, double>) {
    x = lu_d.Solve(q);
  } else {
    // Same basis in T arithmetic: derivatives by the implicit function theorem.
    Eigen::Matrix<T, N, N> B = Eigen::Matrix<T, N, N>::Identity();
    for (int k = 0; k < N; ++k) {
      if (basis(k) >= N) B.col(basis(k) - N) = -M.col(basis(k) - N);
    }
    x = Eigen::PartialPivLU<Eigen::Matrix<T, N, N>>(B).solve(q);
  }
  z->setZero();
  w->setZero();
  for (int i = 0; i < N; ++i) {
    const int k = basis(i) % N;
    if (basis(i) >= N) {
      (*z)(k) = x(k);
    } else {
      (*w)(k) = x(k);
    }
  }

  // Post-solve check on double values (see header comment).
  lcp_internal::CheckSolution<T, N>(Md, qd, *z, *w, options, &info);
  if (warm != nullptr) {
    warm->valid = info.status == LcpStatus::kSolved;
    for (int i = 0; i < N; ++i) warm->z_basic(basis(i) % N) = basis(i) >= N;
  }
  return info;
}

}  // namespace jumpsweep::contact
