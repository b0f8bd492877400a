// Fixed-size dense kernels for double: the 3x3 Cholesky factorization of the
// passive mass block M_pp and the N x N partial-pivot LU of a Lemke basis.
//
// Eigen's LLT and PartialPivLU route even fixed 3x3 / 8x8 matrices through
// its dynamic-size blocked kernels (Ref<OuterStride<-1>>, gemv/trsm with long
// indices, packing). These kernels do the same floating-point operations in
// the same order as Eigen 3.4 does for these sizes, so their results are
// bitwise identical to Eigen's (the time-stepping regression tests pin this):
//   LLT, lower (Eigen llt_inplace::unblocked):
//     L00 = sqrt(A00), L10 = A10 / L00, L20 = A20 / L00,
//     L11 = sqrt(A11 - L10^2), L21 = (A21 - L20 L10) / L11,
//     L22 = sqrt(A22 - (L20^2 + L21^2)).
//   Solve with one right-hand side (unrolled substitution, divisions):
//     y_i = (b_i - sum_{j<i} L_ij y_j) / L_ii,  x_i = (y_i - sum_{j>i} L_ji x_j) / L_ii.
//   Solve with several right-hand sides (Eigen's trsm: reciprocal pivots):
//     forward column-oriented, x_i = b_i * (1 / L_ii), then b_j -= x_i L_ji;
//     backward row-oriented,  x_i = (b_i - sum_{j>i} L_ji x_j) * (1 / L_ii).
//   LU (Eigen partial_lu_impl::unblocked_lu): for k = 0..N-2, pivot row = the
//     first row of max |a_ik|, i >= k; swap whole rows; a_ik /= a_kk (i > k);
//     a_ij -= a_ik a_kj (i, j > k). Solve: the row swaps in order on b, then
//     unit-lower and upper substitution, each inner sum a pairwise tree
//     (Eigen's unrolled reduction: s[a, b) = s[a, m) + s[m, b), m = a + (b - a) / 2).
// Only for double: the Jet paths keep Eigen's decompositions.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <utility>

namespace jumpsweep::dense {

// Cholesky factor L of a symmetric positive definite 3x3 A (lower triangle read).
struct Llt3 {
  double l00, l10, l20, l11, l21, l22;

  explicit Llt3(const Eigen::Matrix3d& A) {
    l00 = std::sqrt(A(0, 0));
    l10 = A(1, 0) / l00;
    l20 = A(2, 0) / l00;
    l11 = std::sqrt(A(1, 1) - l10 * l10);
    l21 = (A(2, 1) - l20 * l10) / l11;
    l22 = std::sqrt(A(2, 2) - (l20 * l20 + l21 * l21));
  }

  // A^-1 b, one right-hand side.
  Eigen::Vector3d Solve(const Eigen::Vector3d& b) const {
    const double y0 = b(0) / l00;
    const double y1 = (b(1) - l10 * y0) / l11;
    const double y2 = (b(2) - (l20 * y0 + l21 * y1)) / l22;
    Eigen::Vector3d x;
    x(2) = y2 / l22;
    x(1) = (y1 - l21 * x(2)) / l11;
    x(0) = (y0 - (l10 * x(1) + l20 * x(2))) / l00;
    return x;
  }

  // A^-1 B for a block of right-hand sides (the arithmetic of Eigen's trsm).
  template <int C>
  Eigen::Matrix<double, 3, C> SolveBlock(const Eigen::Matrix<double, 3, C>& B) const {
    const double a0 = 1.0 / l00, a1 = 1.0 / l11, a2 = 1.0 / l22;
    Eigen::Matrix<double, 3, C> X;
    for (int j = 0; j < C; ++j) {
      double b0 = B(0, j), b1 = B(1, j), b2 = B(2, j);
      b0 *= a0;
      b1 -= b0 * l10;
      b2 -= b0 * l20;
      b1 *= a1;
      b2 -= b1 * l21;
      b2 *= a2;
      X(2, j) = b2 * a2;
      X(1, j) = (b1 - l21 * X(2, j)) * a1;
      X(0, j) = (b0 - (l10 * X(1, j) + l20 * X(2, j))) * a0;
    }
    return X;
  }
};

namespace internal {
// Pairwise sum of a[i] * x[i] for i in [Begin, End), Eigen's unrolled order.
template <int Begin, int End, typename Row, typename Vec>
inline double TreeDot(const Row& a, const Vec& x) {
  if constexpr (End - Begin == 1) {
    return a(Begin) * x(Begin);
  } else {
    constexpr int kMid = Begin + (End - Begin) / 2;
    return TreeDot<Begin, kMid>(a, x) + TreeDot<kMid, End>(a, x);
  }
}

// Forward substitution row I.. of a unit-lower LU (x overwritten in place).
template <int N, int I>
inline void ForwardUnitLower(const Eigen::Matrix<double, N, N>& lu, Eigen::Matrix<double, N, 1>& x) {
  if constexpr (I < N) {
    if constexpr (I > 0) x(I) -= TreeDot<0, I>(lu.row(I), x);
    ForwardUnitLower<N, I + 1>(lu, x);
  }
}

// Backward substitution, row I and then the rows above it.
template <int N, int I>
inline void BackwardUpper(const Eigen::Matrix<double, N, N>& lu, Eigen::Matrix<double, N, 1>& x) {
  if constexpr (I >= 0) {
    if constexpr (I < N - 1) x(I) -= TreeDot<I + 1, N>(lu.row(I), x);
    x(I) /= lu(I, I);
    BackwardUpper<N, I - 1>(lu, x);
  }
}
}  // namespace internal

// P A = L U with partial (row) pivoting, L unit lower, both in `lu`.
template <int N>
struct PartialPivLu {
  Eigen::Matrix<double, N, N> lu;
  std::array<int, N> swap_row;  // row k was swapped with swap_row[k] >= k

  explicit PartialPivLu(const Eigen::Matrix<double, N, N>& A) : lu(A) {
    for (int k = 0; k < N - 1; ++k) {
      int p = k;
      double biggest = std::abs(lu(k, k));
      for (int i = k + 1; i < N; ++i) {
        const double a = std::abs(lu(i, k));
        if (a > biggest) {
          biggest = a;
          p = i;
        }
      }
      swap_row[k] = p;
      if (biggest != 0.0) {
        if (p != k) lu.row(k).swap(lu.row(p));
        const double pivot = lu(k, k);
        for (int i = k + 1; i < N; ++i) lu(i, k) /= pivot;
      }
      // Rows with a zero multiplier l_ik are skipped: a_ij - 0 * u_kj = a_ij
      // for finite u_kj, except that -0 may become +0, so the factors and
      // every nonzero of the solution are bitwise Eigen's, zeros up to sign.
      int rows[N];
      int n_rows = 0;
      for (int i = k + 1; i < N; ++i) {
        if (lu(i, k) != 0.0) rows[n_rows++] = i;
      }
      for (int j = k + 1; j < N; ++j) {
        const double ukj = lu(k, j);
        for (int r = 0; r < n_rows; ++r) lu(rows[r], j) -= lu(rows[r], k) * ukj;
      }
    }
    swap_row[N - 1] = N - 1;
  }

  // |U_kk|, the pivots' magnitudes.
  Eigen::Matrix<double, N, 1> AbsPivots() const { return lu.diagonal().cwiseAbs(); }

  // A^-1 b.
  Eigen::Matrix<double, N, 1> Solve(const Eigen::Matrix<double, N, 1>& b) const {
    Eigen::Matrix<double, N, 1> x = b;
    for (int k = 0; k < N; ++k) std::swap(x(k), x(swap_row[k]));
    internal::ForwardUnitLower<N, 0>(lu, x);
    internal::BackwardUpper<N, N - 1>(lu, x);
    return x;
  }
};

}  // namespace jumpsweep::dense
