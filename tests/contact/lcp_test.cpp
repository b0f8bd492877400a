// Tests of engine/contact/lcp.h (Lemke's method):
//  1. brute-force enumeration of all 2^N complementary bases on random P and PSD LCPs,
//  2. agreement with Siconos numerics' lexicographic Lemke on random P-matrix LCPs,
//  3. degenerate / infeasible / edge cases and failure statuses,
//  4. Jet derivatives against central differences.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "engine/contact/lcp.h"

#include <ceres/jet.h>
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

// Siconos numerics C API (test-only dependency).
#include "LCP_Solvers.h"
#include "LinearComplementarityProblem.h"
#include "NumericsMatrix.h"
#include "SolverOptions.h"
#include "lcp_cst.h"

namespace jumpsweep::contact {
namespace {

template <int N>
using Mat = Eigen::Matrix<double, N, N>;
template <int N>
using Vec = Eigen::Matrix<double, N, 1>;

template <int N>
Mat<N> RandomMat(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Mat<N> A;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) A(i, j) = g(rng);
  return A;
}

template <int N>
Vec<N> RandomVec(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vec<N> v;
  for (int i = 0; i < N; ++i) v(i) = g(rng);
  return v;
}

// Random P-matrix: one of (a) A A^T + eps I (SPD), (b) SPD + skew (positive
// definite, non-symmetric), (c) strictly row-diagonally-dominant with positive
// diagonal (a P-matrix, generally not positive definite).
template <int N>
Mat<N> RandomPMatrix(std::mt19937& rng, int kind) {
  const Mat<N> A = RandomMat<N>(rng);
  if (kind == 0) return A * A.transpose() + 0.1 * Mat<N>::Identity();
  if (kind == 1) {
    const Mat<N> S = RandomMat<N>(rng);
    return A * A.transpose() + 0.1 * Mat<N>::Identity() + (S - S.transpose());
  }
  Mat<N> D = A;
  for (int i = 0; i < N; ++i) {
    D(i, i) = 0;
    D(i, i) = D.row(i).cwiseAbs().sum() + 0.1 + std::abs(A(i, i));
  }
  return D;
}

struct Enumerated {
  std::vector<Eigen::VectorXd> z, w;
};

// All solutions at complementary bases: for each subset S (z_S basic, w basic
// elsewhere) solve B x = q with B.col(i) = -M.col(i) (i in S) or e_i, and keep it
// if x >= -tol. Singular bases are skipped.
Enumerated EnumerateSolutions(const Eigen::MatrixXd& M, const Eigen::VectorXd& q) {
  const int n = static_cast<int>(q.size());
  Enumerated out;
  for (int mask = 0; mask < (1 << n); ++mask) {
    Eigen::MatrixXd B = Eigen::MatrixXd::Identity(n, n);
    for (int i = 0; i < n; ++i)
      if (mask & (1 << i)) B.col(i) = -M.col(i);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(B);
    if (!lu.isInvertible()) continue;
    const Eigen::VectorXd x = lu.solve(q);
    if ((B * x - q).norm() > 1e-9 * (1 + q.norm())) continue;
    if (x.minCoeff() < -1e-10) continue;
    Eigen::VectorXd z = Eigen::VectorXd::Zero(n), w = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i) ((mask & (1 << i)) ? z : w)(i) = x(i);
    out.z.push_back(z);
    out.w.push_back(w);
  }
  return out;
}

// Independent validity check of (z, w) for LCP(q, M).
template <int N>
void CheckValid(const Mat<N>& M, const Vec<N>& q, const Vec<N>& z, const Vec<N>& w, double tol) {
  const double s = 1 + q.cwiseAbs().maxCoeff() + M.cwiseAbs().maxCoeff() * z.cwiseAbs().maxCoeff();
  CHECK(z.minCoeff() >= -tol * s);
  CHECK(w.minCoeff() >= -tol * s);
  CHECK((M * z + q - w).cwiseAbs().maxCoeff() <= tol * s);
  CHECK(z.cwiseProduct(w).cwiseAbs().maxCoeff() <= tol * s * s);
}

template <int N>
void BruteForceP(std::mt19937& rng, int count) {
  for (int t = 0; t < count; ++t) {
    const Mat<N> M = RandomPMatrix<N>(rng, t % 3);
    const Vec<N> q = RandomVec<N>(rng);
    Vec<N> z, w;
    const LcpInfo info = SolveLcp<double, N>(M, q, &z, &w);
    REQUIRE_MESSAGE(info.status == LcpStatus::kSolved, LcpStatusName(info.status));
    CheckValid<N>(M, q, z, w, 1e-9);
    const Enumerated all = EnumerateSolutions(M, q);
    REQUIRE(all.z.size() >= 1);
    // Unique solution for a P-matrix (several enumerated copies can only occur
    // at degenerate solutions, where they coincide).
    for (size_t k = 0; k < all.z.size(); ++k) {
      CHECK((all.z[k] - z).cwiseAbs().maxCoeff() < 1e-8 * (1 + z.norm()));
      CHECK((all.w[k] - w).cwiseAbs().maxCoeff() < 1e-8 * (1 + w.norm()));
    }
  }
}

// PSD (rank deficient, optionally plus a skew part) with a solvable q =
// w0 - M z0 built from a complementary pair z0, w0 >= 0. Solutions need not be
// unique; Lemke's must be valid, and for symmetric PSD M, w is unique across
// all solutions (z1 - z2 lies in the null space of M), so it must match.
template <int N>
void BruteForcePsd(std::mt19937& rng, int count) {
  std::uniform_int_distribution<int> rank_dist(1, N - 1);
  std::uniform_int_distribution<int> coin(0, 2);
  std::uniform_real_distribution<double> u(0.0, 2.0);
  for (int t = 0; t < count; ++t) {
    const int rank = rank_dist(rng);
    const Eigen::MatrixXd A = Eigen::MatrixXd(RandomMat<N>(rng)).leftCols(rank);
    Mat<N> M = A * A.transpose();
    const bool symmetric = t % 2 == 0;
    if (!symmetric) {
      const Mat<N> S = RandomMat<N>(rng);
      M += S - S.transpose();
    }
    Vec<N> z0 = Vec<N>::Zero(), w0 = Vec<N>::Zero();
    for (int i = 0; i < N; ++i) {
      const int c = coin(rng);  // z0 > 0, w0 > 0, or both zero (degenerate)
      if (c == 0) z0(i) = u(rng);
      if (c == 1) w0(i) = u(rng);
    }
    const Vec<N> q = w0 - M * z0;
    Vec<N> z, w;
    const LcpInfo info = SolveLcp<double, N>(M, q, &z, &w);
    REQUIRE_MESSAGE(info.status == LcpStatus::kSolved, LcpStatusName(info.status));
    CheckValid<N>(M, q, z, w, 1e-8);
    const Enumerated all = EnumerateSolutions(M, q);
    REQUIRE(all.z.size() >= 1);
    if (symmetric) {
      for (size_t k = 0; k < all.w.size(); ++k) {
        CHECK((all.w[k] - w).cwiseAbs().maxCoeff() < 1e-7 * (1 + w.norm()));
      }
    }
  }
}

TEST_CASE("Lemke matches brute-force enumeration on random P-matrix LCPs") {
  std::mt19937 rng(12345);
  BruteForceP<1>(rng, 100);
  BruteForceP<2>(rng, 400);
  BruteForceP<3>(rng, 400);
  BruteForceP<4>(rng, 400);
  BruteForceP<5>(rng, 400);
  BruteForceP<6>(rng, 400);
}

TEST_CASE("Lemke solves random solvable PSD LCPs (brute-force cross-check)") {
  std::mt19937 rng(777);
  BruteForcePsd<2>(rng, 300);
  BruteForcePsd<3>(rng, 300);
  BruteForcePsd<4>(rng, 300);
  BruteForcePsd<5>(rng, 300);
  BruteForcePsd<6>(rng, 300);
}

// Siconos' lexicographic Lemke (SICONOS_LCP_LEMKE) on the same problem.
template <int N>
int SiconosLemke(const Mat<N>& M, const Vec<N>& q, Vec<N>* z, Vec<N>* w) {
  LinearComplementarityProblem* problem = newLCP();
  problem->size = N;
  problem->M = NM_create(NM_DENSE, N, N);
  Eigen::Map<Mat<N>>(problem->M->matrix0) = M;  // column-major, like Eigen's default
  problem->q = static_cast<double*>(std::malloc(N * sizeof(double)));
  Eigen::Map<Vec<N>>(problem->q) = q;
  // Created once and reused: solver_options_create leaks ~120 bytes per call in
  // Siconos 4.5 (seen with LeakSanitizer), solver_options_delete does not free it.
  static SolverOptions* const options = solver_options_create(SICONOS_LCP_LEMKE);
  z->setZero();
  w->setZero();
  const int status = lcp_driver_DenseMatrix(problem, z->data(), w->data(), options);
  freeLinearComplementarityProblem(problem);
  return status;
}

template <int N>
void CompareSiconos(std::mt19937& rng, int count) {
  for (int t = 0; t < count; ++t) {
    const Mat<N> M = RandomPMatrix<N>(rng, t % 3);
    const Vec<N> q = RandomVec<N>(rng);
    Vec<N> z, w, zs, ws;
    const LcpInfo info = SolveLcp<double, N>(M, q, &z, &w);
    REQUIRE(info.status == LcpStatus::kSolved);
    REQUIRE(SiconosLemke<N>(M, q, &zs, &ws) == 0);
    CHECK((z - zs).cwiseAbs().maxCoeff() < 1e-8 * (1 + z.norm()));
    CHECK((w - ws).cwiseAbs().maxCoeff() < 1e-8 * (1 + w.norm()));
  }
}

TEST_CASE("Lemke agrees with Siconos numerics lexicolemke") {
  std::mt19937 rng(2024);
  CompareSiconos<2>(rng, 200);
  CompareSiconos<3>(rng, 200);
  CompareSiconos<4>(rng, 200);
  CompareSiconos<6>(rng, 200);
  CompareSiconos<8>(rng, 300);
}

TEST_CASE("trivial case q >= 0 returns z = 0 without pivoting") {
  std::mt19937 rng(1);
  const Mat<3> M = RandomPMatrix<3>(rng, 0);
  const Vec<3> q(0.5, 0.0, 2.0);
  Vec<3> z, w;
  const LcpInfo info = SolveLcp<double, 3>(M, q, &z, &w);
  CHECK(info.status == LcpStatus::kSolved);
  CHECK(info.pivots == 0);
  CHECK(z == Vec<3>::Zero());
  CHECK(w == q);
}

TEST_CASE("degenerate problems with ratio ties") {
  // q with zeros and repeated entries: every first-step and many later ratio
  // tests tie. Integer data makes ties exact in floating point.
  SUBCASE("identity with tied and zero q") {
    const Vec<4> q(-1, -1, 0, -1);
    Vec<4> z, w;
    const LcpInfo info = SolveLcp<double, 4>(Mat<4>::Identity(), q, &z, &w);
    REQUIRE(info.status == LcpStatus::kSolved);
    CHECK(z.isApprox(Vec<4>(1, 1, 0, 1)));
    CHECK(w.cwiseAbs().maxCoeff() < 1e-14);
  }
  SUBCASE("all-ones plus identity, q = -1 (all ties)") {
    const Mat<5> M = Mat<5>::Ones() + Mat<5>::Identity();
    const Vec<5> q = -Vec<5>::Ones();
    Vec<5> z, w;
    const LcpInfo info = SolveLcp<double, 5>(M, q, &z, &w);
    REQUIRE(info.status == LcpStatus::kSolved);
    CHECK((z - Vec<5>::Constant(1.0 / 6.0)).cwiseAbs().maxCoeff() < 1e-12);
  }
  SUBCASE("Murty's triangular P-matrix (1 on diagonal, 2 above), integer q") {
    // Triangular with unit diagonal: a P-matrix; with q = -1 many pivots are
    // needed and ratio ties abound.
    Mat<6> M = Mat<6>::Identity();
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j) M(i, j) = 2;
    for (const Mat<6>& MM : {Mat<6>(M), Mat<6>(M.transpose())}) {
      for (int pattern = 0; pattern < 729; ++pattern) {  // q in {-1, 0, 1}^6
        Vec<6> q;
        int p = pattern;
        for (int i = 0; i < 6; ++i, p /= 3) q(i) = (p % 3) - 1.0;
        Vec<6> z, w;
        const LcpInfo info = SolveLcp<double, 6>(MM, q, &z, &w);
        REQUIRE_MESSAGE(info.status == LcpStatus::kSolved, LcpStatusName(info.status));
        const Enumerated all = EnumerateSolutions(MM, q);
        REQUIRE(all.z.size() >= 1);
        CHECK((all.z[0] - z).cwiseAbs().maxCoeff() < 1e-12);
      }
    }
  }
  SUBCASE("random small-integer P-matrices with q in {-1,0,1}^N") {
    std::mt19937 rng(99);
    std::uniform_int_distribution<int> entry(-2, 2), qv(-1, 1);
    for (int t = 0; t < 2000; ++t) {
      Mat<5> M;
      for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j) M(i, j) = entry(rng);
      for (int i = 0; i < 5; ++i) M(i, i) = M.row(i).cwiseAbs().sum() - std::abs(M(i, i)) + 1;
      Vec<5> q;
      for (int i = 0; i < 5; ++i) q(i) = qv(rng);
      Vec<5> z, w;
      const LcpInfo info = SolveLcp<double, 5>(M, q, &z, &w);
      REQUIRE_MESSAGE(info.status == LcpStatus::kSolved, LcpStatusName(info.status));
      const Enumerated all = EnumerateSolutions(M, q);
      REQUIRE(all.z.size() >= 1);
      CHECK((all.z[0] - z).cwiseAbs().maxCoeff() < 1e-12);
    }
  }
}

// Degenerate instances (q = -1: the first ratio test is an N-way tie) on which
// Lemke with a plain tie rule, lowest or highest row index, without the
// lexicographic test, cycles (found by random search over integer data). The
// lexicographic rule must terminate with a valid solution in a few pivots.
TEST_CASE("lexicographic ratio test prevents cycling") {
  const double kCyclingM[3][16] = {{-1, 2, 0, -1, -2, 1, 2, 0, 2, -2, 1, 0, 2, -1, 2, 0},
                                   {-1, 1, 2, -2, 1, 0, 0, 1, -2, -1, -1, 2, 2, -2, -1, 2},
                                   {2, -2, 1, -1, 1, 1, 1, -1, 0, 2, 0, 1, 0, 2, 1, 0}};
  for (const auto& data : kCyclingM) {
    const Mat<4> M = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(data);
    const Vec<4> q = -Vec<4>::Ones();
    Vec<4> z, w;
    const LcpInfo info = SolveLcp<double, 4>(M, q, &z, &w);
    REQUIRE_MESSAGE(info.status == LcpStatus::kSolved, LcpStatusName(info.status));
    CHECK(info.pivots <= 12);
    CheckValid<4>(M, q, z, w, 1e-12);
  }
  // Random integer data with q in {-1, 0}^N: heavily degenerate, mostly not
  // copositive, so ray termination is allowed, but Lemke must never run into
  // the pivot limit (that would be cycling) and solutions must be valid.
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> entry(-2, 2), qv(-1, 0);
  int solved = 0;
  for (int t = 0; t < 20000; ++t) {
    Mat<4> M;
    Vec<4> q, z, w;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) M(i, j) = entry(rng);
    for (int i = 0; i < 4; ++i) q(i) = qv(rng);
    LcpOptions options;
    options.max_pivots = 100;
    const LcpInfo info = SolveLcp<double, 4>(M, q, &z, &w, options);
    REQUIRE_MESSAGE(info.status != LcpStatus::kMaxPivots, "cycled on M=\n" << M);
    CHECK(info.status != LcpStatus::kCheckFailed);
    if (info.status == LcpStatus::kSolved) {
      ++solved;
      CheckValid<4>(M, q, z, w, 1e-12);
    }
  }
  CHECK(solved > 2000);
}

TEST_CASE("infeasible problems end in ray termination, never kSolved") {
  Vec<2> z, w;
  SUBCASE("M = -I, q < 0") {
    const LcpInfo info = SolveLcp<double, 2>(-Mat<2>::Identity(), Vec<2>(-1, -2), &z, &w);
    CHECK(info.status == LcpStatus::kRayTermination);
    CHECK(z.hasNaN());
  }
  SUBCASE("skew-symmetric M = [[0,-1],[1,0]], q = (-1,-1)") {
    // w1 = -z2 - 1 < 0 for every z >= 0: infeasible; M is PSD (copositive-plus)
    // so Lemke must stop on a ray.
    Mat<2> M;
    M << 0, -1, 1, 0;
    const LcpInfo info = SolveLcp<double, 2>(M, Vec<2>(-1, -1), &z, &w);
    CHECK(info.status == LcpStatus::kRayTermination);
  }
  SUBCASE("zero row with negative q") {
    Mat<2> M;
    M << 2, 1, 0, 0;
    const LcpInfo info = SolveLcp<double, 2>(M, Vec<2>(-1, -1), &z, &w);
    CHECK(info.status == LcpStatus::kRayTermination);
  }
  SUBCASE("M = 0, q with a negative entry") {
    const LcpInfo info = SolveLcp<double, 2>(Mat<2>::Zero(), Vec<2>(1, -1), &z, &w);
    CHECK(info.status == LcpStatus::kRayTermination);
  }
}

TEST_CASE("zero rows with feasible q are solved") {
  Mat<3> M;
  M << 2, 1, 0, 0, 0, 0, 1, 0, 3;
  const Vec<3> q(-2, 0.5, -3);
  Vec<3> z, w;
  const LcpInfo info = SolveLcp<double, 3>(M, q, &z, &w);
  REQUIRE(info.status == LcpStatus::kSolved);
  CheckValid<3>(M, q, z, w, 1e-12);
  CHECK(w(1) == doctest::Approx(0.5));
}

TEST_CASE("failure statuses are reported, not silent zeros") {
  const Mat<4> M = Mat<4>::Ones() + Mat<4>::Identity();
  const Vec<4> q(-1, -2, -3, -4);
  Vec<4> z, w;
  LcpOptions options;
  REQUIRE(SolveLcp<double, 4>(M, q, &z, &w, options).status == LcpStatus::kSolved);
  options.max_pivots = 1;
  CHECK(SolveLcp<double, 4>(M, q, &z, &w, options).status == LcpStatus::kMaxPivots);
  CHECK(z.hasNaN());  // failures never leave a plausible-looking answer
  CHECK(w.hasNaN());
  options = LcpOptions{};
  options.check_tolerance = -1.0;  // impossible to satisfy: the check must fire
  CHECK(SolveLcp<double, 4>(M, q, &z, &w, options).status == LcpStatus::kCheckFailed);
  CHECK(std::string(LcpStatusName(LcpStatus::kRayTermination)) == "ray_termination");
}

TEST_CASE("Jet derivatives match central differences") {
  constexpr int kN = 6;
  constexpr int kK = 5;
  using J = ceres::Jet<double, kK>;
  std::mt19937 rng(4242);
  int tested = 0;
  for (int attempt = 0; attempt < 200 && tested < 20; ++attempt) {
    const Mat<kN> M = RandomPMatrix<kN>(rng, attempt % 3);
    const Vec<kN> q = RandomVec<kN>(rng);
    Vec<kN> z, w;
    REQUIRE(SolveLcp<double, kN>(M, q, &z, &w).status == LcpStatus::kSolved);
    // Strictly complementary solutions only: the basis is locally constant.
    if ((z + w).minCoeff() < 1e-2 || (z.array() > 0).count() < 2) continue;
    ++tested;
    // Seeds: q0, q3, M(1,1), M(0,4), M(5,2).
    const int seed_q[2] = {0, 3};
    const int seed_m[3][2] = {{1, 1}, {0, 4}, {5, 2}};
    Eigen::Matrix<J, kN, kN> Mj = M.cast<J>();
    Eigen::Matrix<J, kN, 1> qj = q.cast<J>();
    qj(seed_q[0]).v[0] = 1;
    qj(seed_q[1]).v[1] = 1;
    for (int s = 0; s < 3; ++s) Mj(seed_m[s][0], seed_m[s][1]).v[2 + s] = 1;
    Eigen::Matrix<J, kN, 1> zj, wj;
    REQUIRE(SolveLcp<J, kN>(Mj, qj, &zj, &wj).status == LcpStatus::kSolved);
    // In a fixed basis z_B = -M_BB^-1 q_B: linear in q (no truncation
    // error), rational in M (truncation O(h^2): 6e-9 at h = 1e-4). Round-off
    // ~1e-16 cond(M_BB) |z| / h. Worst seen at h = 1e-6: 3.8e-10 relative
    // (|z| <= 7.3, |dz| <= 6.2), round-off-bound (3.3e-9 at 1e-7). Tolerance
    // 1e-5 relative with a floor of 1e-5: 2e4x margin; a derivative taken
    // in the wrong basis is off by O(1).
    const double h = 1e-6;
    for (int s = 0; s < kK; ++s) {
      Mat<kN> Mp = M, Mm = M;
      Vec<kN> qp = q, qm = q;
      if (s < 2) {
        qp(seed_q[s]) += h;
        qm(seed_q[s]) -= h;
      } else {
        Mp(seed_m[s - 2][0], seed_m[s - 2][1]) += h;
        Mm(seed_m[s - 2][0], seed_m[s - 2][1]) -= h;
      }
      Vec<kN> zp, wp, zm, wm;
      REQUIRE(SolveLcp<double, kN>(Mp, qp, &zp, &wp).status == LcpStatus::kSolved);
      REQUIRE(SolveLcp<double, kN>(Mm, qm, &zm, &wm).status == LcpStatus::kSolved);
      for (int i = 0; i < kN; ++i) {
        CHECK(zj(i).a == doctest::Approx(z(i)).epsilon(1e-14));
        CHECK(zj(i).v[s] == doctest::Approx((zp(i) - zm(i)) / (2 * h)).epsilon(1e-5));
        CHECK(wj(i).v[s] == doctest::Approx((wp(i) - wm(i)) / (2 * h)).epsilon(1e-5));
      }
    }
    // Some seeds must actually move the solution (otherwise the test is vacuous).
    double total = 0;
    for (int i = 0; i < kN; ++i) total += zj(i).v.cwiseAbs().sum();
    CHECK(total > 1e-3);
  }
  CHECK(tested >= 10);
}

TEST_CASE("production size N = 8 compiles and solves with Jet<double, 15>") {
  using J = ceres::Jet<double, 15>;
  std::mt19937 rng(8);
  const Mat<8> M = RandomPMatrix<8>(rng, 0);
  const Vec<8> q = RandomVec<8>(rng);
  Eigen::Matrix<J, 8, 8> Mj = M.cast<J>();
  Eigen::Matrix<J, 8, 1> qj = q.cast<J>(), zj, wj;
  for (int i = 0; i < 8; ++i) qj(i).v[i] = 1;
  Vec<8> z, w;
  REQUIRE(SolveLcp<double, 8>(M, q, &z, &w).status == LcpStatus::kSolved);
  REQUIRE(SolveLcp<J, 8>(Mj, qj, &zj, &wj).status == LcpStatus::kSolved);
  for (int i = 0; i < 8; ++i) CHECK(zj(i).a == doctest::Approx(z(i)).epsilon(1e-14));
}

TEST_CASE("warm start: the previous basis is accepted without pivoting, a wrong one falls back to Lemke") {
  std::mt19937 rng(4242);
  int accepted = 0, rejected = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Mat<6> M = RandomPMatrix<6>(rng, trial % 3);
    const Vec<6> q = RandomVec<6>(rng);
    Vec<6> z_cold, w_cold;
    LcpWarmStart<6> warm;
    const LcpInfo cold = SolveLcp<double, 6>(M, q, &z_cold, &w_cold, {}, &warm);
    REQUIRE(cold.status == LcpStatus::kSolved);
    REQUIRE(warm.valid);
    // Same problem, warm: the stored basis solves it with zero pivots and the
    // same basis system, so the result is bitwise the cold one.
    Vec<6> z, w;
    const LcpInfo again = SolveLcp<double, 6>(M, q, &z, &w, {}, &warm);
    CHECK(again.status == LcpStatus::kSolved);
    if (q.minCoeff() < 0) CHECK(again.pivots == 0);
    CHECK(z == z_cold);
    CHECK(w == w_cold);
    // A different q: the warm basis is either exactly feasible (accepted) or
    // rejected, and Lemke's unique P-matrix solution is returned either way.
    const Vec<6> q2 = RandomVec<6>(rng);
    Vec<6> z2, w2, z2_ref, w2_ref;
    const LcpInfo ref = SolveLcp<double, 6>(M, q2, &z2_ref, &w2_ref);
    const LcpInfo warm2 = SolveLcp<double, 6>(M, q2, &z2, &w2, {}, &warm);
    REQUIRE(ref.status == LcpStatus::kSolved);
    CHECK(warm2.status == LcpStatus::kSolved);
    CHECK((z2 - z2_ref).cwiseAbs().maxCoeff() <= 1e-9 * (1.0 + z2_ref.cwiseAbs().maxCoeff()));
    CHECK((w2 - w2_ref).cwiseAbs().maxCoeff() <= 1e-9 * (1.0 + w2_ref.cwiseAbs().maxCoeff()));
    if (q2.minCoeff() < 0) (warm2.pivots == 0 ? accepted : rejected)++;
  }
  MESSAGE("warm basis accepted " << accepted << ", rejected " << rejected);
  CHECK(rejected > 0);
}

}  // namespace
}  // namespace jumpsweep::contact
