// Planar floating-base rigid-body dynamics of the leg, templated on T.
//
// Equations of motion (MODEL.md §4):  M(q) vdot + b(q, v) = S^T tau + Q_s + J_c^T lambda.
// By the principle of virtual power (Kane's equations) over the four links,
//   M = sum_i m_i J_i^T J_i + I_i G_i^T G_i,
//   b = sum_i m_i J_i^T (Jdot_i v + g e_z),
// with J_i the Jacobian of link i's COM and G_i its (constant) angular row;
// in the plane the rotational terms carry no velocity product.
#pragma once

#include "engine/dynamics/kinematics.h"

namespace jumpsweep {

template <typename T>
struct Dynamics {
  Mat6<T> M;            // (kNq x kNq) mass matrix, kg / kg m / kg m^2
  Vec6<T> b;            // (kNq) Coriolis + centrifugal + gravity, N / N m
  Vec2<T> com;          // whole-body COM in World, m
  Jac2<T> J_com;        // (2 x kNq) COM Jacobian
  Vec2<T> com_vel;      // J_com v, m/s
  T angmom_com;         // angular momentum about the COM, kg m^2/s
};

// Link i's Jacobian is J = [I_2 | j_2 .. j_5] (kinematics.h), so
// m J^T J has m on (0,0), (1,1), m J(k, c) on (k, c) and (c, k) for k < 2 <= c,
// and m (J(0,r) J(0,c) + J(1,r) J(1,c)) on the 4 x 4 angle block; the
// rotational term I_i G_i^T G_i touches the angle block only. M is filled link
// by link in that order (the angle block symmetric, computed once per pair),
// the same sums as M += (J^T J) m + G_i^T G_i I_i over the full 6 x 6.
template <typename T>
void ComputeDynamics(const RobotModel& model, const Kinematics<T>& kin, const Vec6<T>& v,
                     Dynamics<T>* dyn) {
  static const Eigen::Matrix<double, kNumLinks, kNq> G = AngularJacobian();
  const double g = model.gravity_mps2;
  const double m_total = model.TotalMass();
  dyn->M.setZero();
  dyn->b.setZero();
  dyn->com.setZero();
  dyn->J_com.setZero();
  for (int i = 0; i < kNumLinks; ++i) {
    const double m = model.mass_kg[i];
    const double I = model.inertia_kgm2[i];
    const auto& pk = kin.com[i];
    const auto& J = pk.J;
    const T tm = T(m);
    dyn->M(0, 0) += T(1.0) * tm;
    dyn->M(1, 1) += T(1.0) * tm;
    for (int c = 2; c < kNq; ++c) {
      dyn->M(0, c) += J(0, c) * tm;
      dyn->M(1, c) += J(1, c) * tm;
      for (int r = 2; r <= c; ++r) {
        dyn->M(r, c) += (J(0, r) * J(0, c) + J(1, r) * J(1, c)) * tm;
        dyn->M(r, c) += T(G(i, r) * G(i, c) * I);
      }
    }
    Vec2<T> acc = pk.jdot_v;
    acc(1) += T(g);
    const Vec2<T> f = acc * tm;
    dyn->b(0) += f(0);
    dyn->b(1) += f(1);
    for (int c = 2; c < kNq; ++c) dyn->b(c) += J(0, c) * f(0) + J(1, c) * f(1);
    dyn->com += pk.p * T(m / m_total);
    dyn->J_com += pk.J * T(m / m_total);
  }
  // Mirror; the cross terms (0, c), (1, c) last received + 0 from the
  // rotational term in the full-matrix sum, which turns a -0 into +0.
  for (int c = 2; c < kNq; ++c) {
    dyn->M(0, c) += T(0.0);
    dyn->M(1, c) += T(0.0);
    for (int r = 0; r < c; ++r) dyn->M(c, r) = dyn->M(r, c);
  }
  dyn->M(1, 0) = dyn->M(0, 1);
  dyn->com_vel = dyn->J_com * v;
  // H_com = sum_i I_i omega_i + m_i (p_i - p_com) x (pdot_i - v_com), planar cross.
  dyn->angmom_com = T(0.0);
  for (int i = 0; i < kNumLinks; ++i) {
    const auto& pk = kin.com[i];
    const Vec2<T> r = pk.p - dyn->com;
    const Vec2<T> u = pk.J * v - dyn->com_vel;
    dyn->angmom_com += T(model.inertia_kgm2[i]) * kin.omega[i] +
                       T(model.mass_kg[i]) * (r(0) * u(1) - r(1) * u(0));
  }
}

// Energies, for checks (not needed by the time stepping): kinetic
// 0.5 v^T M v and gravitational potential sum_i m_i g z_i, J.
template <typename T>
T KineticEnergy(const Dynamics<T>& dyn, const Vec6<T>& v) {
  return T(0.5) * v.dot(dyn.M * v);
}
template <typename T>
T PotentialEnergy(const RobotModel& model, const Kinematics<T>& kin) {
  T V = T(0.0);
  for (int i = 0; i < kNumLinks; ++i) V += T(model.mass_kg[i] * model.gravity_mps2) * kin.com[i].p(1);
  return V;
}

}  // namespace jumpsweep
