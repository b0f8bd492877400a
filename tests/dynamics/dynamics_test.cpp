// Rigid-body dynamics: mass matrix, bias against the Lagrangian, the static squat.
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "engine/dynamics/dynamics.h"
#include "engine/dynamics/spring.h"

using namespace jumpsweep;

namespace {

RobotModel PaperModel(Variant v = Variant::kBiarticular) {
  return MakeRobotModel(MassSetByName("paper"), v, SpringParams{});
}

Dynamics<double> Dyn(const RobotModel& m, const Vec6<double>& q, const Vec6<double>& v) {
  Kinematics<double> kin;
  Dynamics<double> dyn;
  ComputeKinematics(m, q, v, &kin);
  ComputeDynamics(m, kin, v, &dyn);
  return dyn;
}

Vec6<double> RandomVec(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vec6<double> x;
  for (int i = 0; i < 6; ++i) x(i) = u(rng);
  return x;
}

}  // namespace

TEST_CASE("Table I geometry: COM heights, total mass, standing COM") {
  const RobotModel m = PaperModel();
  CHECK(m.TotalMass() == doctest::Approx(4.426));
  Vec6<double> q;
  q << 0, m.d_m, 0, 0, 0, 0;  // zero configuration, sole on the ground
  Kinematics<double> kin;
  ComputeKinematics<double>(m, q, Vec6<double>::Zero(), &kin);
  CHECK(kin.com[kFoot].p(1) == doctest::Approx(0.04675));
  CHECK(kin.com[kCalf].p(1) == doctest::Approx(0.221));
  CHECK(kin.com[kThigh].p(1) == doctest::Approx(0.4755));
  CHECK(kin.com[kTrunk].p(1) == doctest::Approx(0.7875));
  CHECK(Dyn(m, q, Vec6<double>::Zero()).com(1) == doctest::Approx(0.5246).epsilon(1e-4));
}

TEST_CASE("squat angles match MODEL.md §1") {
  const RobotModel m = PaperModel();
  Vec6<double> q;
  q << 0.1, m.d_m, 0, 1.919, -2.094, 0.873;
  Kinematics<double> kin;
  ComputeKinematics<double>(m, q, Vec6<double>::Zero(), &kin);
  const double deg = 180 / M_PI;
  CHECK(kin.alpha[kCalf] * deg == doctest::Approx(-50).epsilon(1e-3));
  CHECK(kin.alpha[kThigh] * deg == doctest::Approx(70).epsilon(1e-3));
  CHECK(kin.alpha[kTrunk] * deg == doctest::Approx(-40).epsilon(1e-3));
}

TEST_CASE("mass matrix is symmetric positive definite") {
  std::mt19937 rng(7);
  for (const char* set : {"paper", "I", "II", "III", "IV", "V"}) {
    const RobotModel m = MakeRobotModel(MassSetByName(set), Variant::kBiarticular, {});
    for (int trial = 0; trial < 50; ++trial) {
      const auto d = Dyn(m, RandomVec(rng, 3.0), RandomVec(rng, 5.0));
      CHECK((d.M - d.M.transpose()).norm() < 1e-12);
      Eigen::SelfAdjointEigenSolver<Mat6<double>> es(d.M);
      CHECK(es.eigenvalues().minCoeff() > 1e-6);
    }
  }
}

TEST_CASE("bias equals the Lagrangian's velocity and gravity terms (finite differences)") {
  // Lagrange: M vdot + b = Q with b = Mdot v - dT/dq + dV/dq, T = v^T M v / 2.
  const RobotModel m = PaperModel();
  std::mt19937 rng(11);
  // Three central differences (Mdot along v, dT/dq, dV/dq), each with
  // truncation O(eps^2) and round-off ~1e-16 (|T| + |V|) / eps. At eps = 1e-6
  // the worst error over the 30 states is 1.5e-9 of 1 + |b| (|b| up to 82):
  // truncation and round-off are balanced there (3.6e-7 at eps = 1e-4, 7.7e-9
  // at 1e-7). The tolerance 1e-6 (1 + |b|) leaves 700x margin; a missing or
  // wrong Coriolis term is off by O(|v|^2) ~ 1-10.
  const double eps = 1e-6;
  for (int trial = 0; trial < 30; ++trial) {
    const Vec6<double> q = RandomVec(rng, 3.0), v = RandomVec(rng, 4.0);
    const auto d = Dyn(m, q, v);
    const Mat6<double> Mdot = (Dyn(m, q + eps * v, v).M - Dyn(m, q - eps * v, v).M) / (2 * eps);
    Vec6<double> dT, dV;
    for (int i = 0; i < 6; ++i) {
      Vec6<double> e = Vec6<double>::Zero();
      e(i) = eps;
      auto energies = [&](const Vec6<double>& qq) {
        Kinematics<double> kin;
        ComputeKinematics(m, qq, v, &kin);
        return std::make_pair(KineticEnergy(Dyn(m, qq, v), v), PotentialEnergy(m, kin));
      };
      const auto ep = energies(q + e), em = energies(q - e);
      dT(i) = (ep.first - em.first) / (2 * eps);
      dV(i) = (ep.second - em.second) / (2 * eps);
    }
    const Vec6<double> b_lagrange = Mdot * v - dT + dV;
    CHECK((d.b - b_lagrange).norm() < 1e-6 * (1 + d.b.norm()));
  }
}

TEST_CASE("static squat: contact forces and torques of MODEL.md §4") {
  // Standing still: J_p^T lambda = g_p (passive rows), tau = g_a (contacts on the foot).
  const RobotModel m = PaperModel(Variant::kConventional);
  Vec6<double> q;
  q << m.heel_m, m.d_m, 0, 1.919, -2.094, 0.873;
  Kinematics<double> kin;
  ComputeKinematics<double>(m, q, Vec6<double>::Zero(), &kin);
  const auto d = Dyn(m, q, Vec6<double>::Zero());
  // Unknowns: heel normal, toe normal, total tangential (split indeterminate).
  Eigen::Matrix3d A;
  A.col(0) = kin.heel.J.row(1).head<3>().transpose();
  A.col(1) = kin.toe.J.row(1).head<3>().transpose();
  A.col(2) = kin.heel.J.row(0).head<3>().transpose();
  const Eigen::Vector3d f = A.fullPivLu().solve(d.b.head<3>());
  CHECK(f(0) == doctest::Approx(5.70).epsilon(0.002));
  CHECK(f(1) == doctest::Approx(37.72).epsilon(0.001));
  CHECK(std::abs(f(2)) < 1e-9);
  CHECK(d.b(3) == doctest::Approx(-2.37).epsilon(0.005));
  CHECK(d.b(4) == doctest::Approx(3.59).epsilon(0.005));
  CHECK(d.b(5) == doctest::Approx(-3.20).epsilon(0.005));
  // COM 74 mm ahead of the ankle.
  CHECK(d.com(0) - q(0) == doctest::Approx(0.074).epsilon(0.01));
}

TEST_CASE("spring length derivatives match central differences; internal to the leg") {
  for (auto geom : {SpringGeometry::kPulley, SpringGeometry::kAttachment}) {
    for (auto var : {Variant::kMonoarticular, Variant::kBiarticular}) {
      SpringParams sp;
      sp.geometry = geom;
      const RobotModel m = MakeRobotModel(MassSetByName("paper"), var, sp);
      for (double qk = -2.5; qk < 0; qk += 0.4) {
        for (double qa = -1.2; qa < 1.2; qa += 0.35) {
          const auto s = ComputeSpringLength(m, qk, qa);
          // Pulley geometry: l is linear in the angles, so the central
          // difference has no truncation error, only round-off
          // ~1e-16 l / h = 2e-11 m/rad (l ~ 0.2 m); the attachment geometry
          // adds truncation O(h^2) (5e-9 at h = 1e-3). Worst seen at h = 1e-6:
          // 4e-11. |dl/dq| <= 0.03 m/rad, so the tolerance 1e-6 (1 + |dl/dq|)
          // is ~1e-6 m/rad absolute: 2e4x margin, still far below the
          // 3% error of a moment arm off by 1 mm.
          const double h = 1e-6;
          const double dk = (ComputeSpringLength(m, qk + h, qa).length -
                             ComputeSpringLength(m, qk - h, qa).length) / (2 * h);
          const double da = (ComputeSpringLength(m, qk, qa + h).length -
                             ComputeSpringLength(m, qk, qa - h).length) / (2 * h);
          CHECK(s.dl_dqa(kKnee) == doctest::Approx(dk).epsilon(1e-6).scale(1.0));
          CHECK(s.dl_dqa(kAnkle) == doctest::Approx(da).epsilon(1e-6).scale(1.0));
          CHECK(s.dl_dqa(kHip) == 0.0);
          if (var == Variant::kMonoarticular) CHECK(s.dl_dqa(kKnee) == 0.0);
        }
      }
    }
  }
}

TEST_CASE("tension law pulls only when stretched; linear law also pushes") {
  SpringParams sp;
  sp.stiffness_N_per_m = 5000;
  RobotModel m = MakeRobotModel(MassSetByName("paper"), Variant::kBiarticular, sp);
  CHECK(SpringTension(m, 0.21, 0.20) == doctest::Approx(50.0));
  CHECK(SpringTension(m, 0.19, 0.20) == 0.0);
  m.spring.law = SpringLaw::kLinear;
  CHECK(SpringTension(m, 0.19, 0.20) == doctest::Approx(-50.0));
}
