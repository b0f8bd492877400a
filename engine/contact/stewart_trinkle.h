// The velocity-level contact LCP of Stewart & Trinkle (1996) with the
// position correction of Anitescu & Potra (1997), for the two foot contacts
// (heel, toe) of MODEL.md §4.
//
// With the passive velocity after the step v_p' = v_free + A p, where
// p = (p_n,heel, p_n,toe, p_t,heel, p_t,toe) (N s) and A = M_pp^-1 J^T, the
// contact velocities are J v_p' = c + D p with D = J A (4 x 4, the Delassus
// matrix) and c = J v_free. Unknowns z = (p_n (2), p+ (2), p- (2), beta (2)),
// p_t = p+ - p-; the LCP 0 <= z  _|_  w = Q z + r >= 0 reads
//   w_n    = D_nn p_n + D_nt (p+ - p-) + c_n + phi/h
//   w_+    = beta + D_tn p_n + D_tt (p+ - p-) + c_t
//   w_-    = beta - D_tn p_n - D_tt (p+ - p-) - c_t
//   w_beta = mu p_n - p+ - p-
#pragma once

#include "engine/common/scalar.h"
#include "engine/contact/lcp.h"
#include "engine/contact/lcp_enumerate.h"
#include "engine/dynamics/types.h"

namespace jumpsweep::contact {

constexpr int kLcpSize = 8;

template <typename T>
struct ContactSolution {
  Vec4<T> impulse;   // (p_n heel, p_n toe, p_t heel, p_t toe), N s
  LcpInfo info;
  bool trivial = false;   // both gaps open: no LCP needed
  bool fallback = false;  // solved by enumeration after Lemke failed
};

// D: (4 x 4) Delassus matrix in (n heel, n toe, t heel, t toe) order, 1/kg.
// c: (4) free contact velocities, m/s. phi: (2) gaps, m. h: step, s.
// warm (double only, may be null): the complementary basis of the last
// Lemke solve, tried first and updated (engine/contact/lcp.h, "Warm start").
template <typename T>
ContactSolution<T> SolveContactLcp(const Eigen::Matrix<T, 4, 4>& D_in, const Vec4<T>& c,
                                   const Vec2<T>& phi, double h, double mu,
                                   double regularization, const LcpOptions& options,
                                   LcpWarmStart<kLcpSize>* warm = nullptr) {
  using std::abs;
  ContactSolution<T> sol;
  sol.impulse.setZero();
  Vec2<T> rn(c(0) + phi(0) / h, c(1) + phi(1) / h);
  // Both normal velocities nonnegative without impulse: p = 0 (with
  // beta = |c_t|) solves the LCP exactly.
  if (ScalarValue(rn(0)) >= 0.0 && ScalarValue(rn(1)) >= 0.0) {
    sol.trivial = true;
    sol.info.status = LcpStatus::kSolved;
    return sol;
  }
  Eigen::Matrix<T, 4, 4> D = D_in;
  const T eps = D.trace() * (regularization / 4.0);
  for (int i = 0; i < 4; ++i) D(i, i) += eps;
  const auto Dnn = D.template block<2, 2>(0, 0), Dnt = D.template block<2, 2>(0, 2);
  const auto Dtn = D.template block<2, 2>(2, 0), Dtt = D.template block<2, 2>(2, 2);
  Eigen::Matrix<T, kLcpSize, kLcpSize> Q;
  Q.setZero();
  const Eigen::Matrix<T, 2, 2> I2 = Eigen::Matrix<T, 2, 2>::Identity();
  Q.template block<2, 2>(0, 0) = Dnn;
  Q.template block<2, 2>(0, 2) = Dnt;
  Q.template block<2, 2>(0, 4) = -Dnt;
  Q.template block<2, 2>(2, 0) = Dtn;
  Q.template block<2, 2>(2, 2) = Dtt;
  Q.template block<2, 2>(2, 4) = -Dtt;
  Q.template block<2, 2>(2, 6) = I2;
  Q.template block<2, 2>(4, 0) = -Dtn;
  Q.template block<2, 2>(4, 2) = -Dtt;
  Q.template block<2, 2>(4, 4) = Dtt;
  Q.template block<2, 2>(4, 6) = I2;
  Q.template block<2, 2>(6, 0) = I2 * T(mu);
  Q.template block<2, 2>(6, 2) = -I2;
  Q.template block<2, 2>(6, 4) = -I2;
  Eigen::Matrix<T, kLcpSize, 1> r;
  r << rn(0), rn(1), c(2), c(3), -c(2), -c(3), T(0.0), T(0.0);
  Eigen::Matrix<T, kLcpSize, 1> z, w;
  sol.info = SolveLcp<T, kLcpSize>(Q, r, &z, &w, options, warm);
  if (sol.info.status != LcpStatus::kSolved) {
    // Lemke ended on a singular basis (degenerate sticking contact): fall
    // back to enumerating the 256 complementary bases.
    sol.info = SolveLcpByEnumeration<T, kLcpSize>(Q, r, &z, &w, options);
    sol.fallback = true;
  }
  if (sol.info.status != LcpStatus::kSolved) return sol;
  sol.impulse << z(0), z(1), z(2) - z(4), z(3) - z(5);
  return sol;
}

}  // namespace jumpsweep::contact
