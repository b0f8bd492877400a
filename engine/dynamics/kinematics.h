// Planar kinematics of the four-link leg (MODEL.md §1-§2), templated on T.
//
// Absolute link angles from q = (x, z, alpha_foot, q_hip, q_knee, q_ankle):
//   alpha_foot  = q2
//   alpha_calf  = alpha_foot - q_ankle
//   alpha_thigh = alpha_calf - q_knee
//   alpha_trunk = alpha_thigh - q_hip
// so omega = G v with the constant matrix G of AngularJacobian().
//
// A body point is p = (x, z) + sum_l R(alpha_l) r_l over the chain of links
// from the ankle to it (r_l: a vector in link l's frame, m). Its Jacobian is
// dp/dv = [I_2, sum_l S R(alpha_l) r_l G_l], S = d/dalpha, and its
// velocity-product acceleration Jdot v = -sum_l omega_l^2 R(alpha_l) r_l.
#pragma once

#include <array>
#include <utility>

#include "engine/dynamics/types.h"
#include "engine/model/robot_model.h"

namespace jumpsweep {

// (kNumLinks x kNq): row l is d alpha_l / dv.
inline Eigen::Matrix<double, kNumLinks, kNq> AngularJacobian() {
  Eigen::Matrix<double, kNumLinks, kNq> G;
  G << 0, 0, 1, 0, 0, 0,    //
      0, 0, 1, 0, 0, -1,    //
      0, 0, 1, 0, -1, -1,   //
      0, 0, 1, -1, -1, -1;  //
  return G;
}

template <typename T>
struct PointKinematics {
  Vec2<T> p;         // position in World, m
  Jac2<T> J;         // (2 x kNq) velocity Jacobian
  Vec2<T> jdot_v;    // velocity-product acceleration Jdot v, m/s^2
};

template <typename T>
struct Kinematics {
  std::array<T, kNumLinks> alpha;        // absolute link angles, rad
  std::array<T, kNumLinks> omega;        // absolute link rates, rad/s
  std::array<T, kNumLinks> cos_a, sin_a;
  std::array<PointKinematics<T>, kNumLinks> com;  // link COMs
  PointKinematics<T> heel, toe;          // contact points
};

namespace internal {

// R(alpha) r for r = (rx, rz) in the link frame.
template <typename T>
Vec2<T> Rotate(const T& c, const T& s, double rx, double rz) {
  return Vec2<T>(c * rx - s * rz, s * rx + c * rz);
}

// A point on the chain ending in link `last`: p = base + sum of the rotated
// link vectors rw_l, in chain order (ankle outwards). With the rows of G
// (foot: +1 on alpha_foot; calf: also -1 on q_ankle; thigh: also -1 on
// q_knee; trunk: also -1 on q_hip), column c of J is the sum, over the chain
// links l with G(l, c) != 0, of G(l, c) S rw_l, S rw = (-rw_z, rw_x), in chain
// order; Jdot v = -sum_l omega_l^2 rw_l. Sums start from zero and run in
// chain order.
template <typename T, int L>
PointKinematics<T> ChainPointFixed(const Kinematics<T>& kin, const Vec6<T>& q,
                                   const std::array<int, L>& links,
                                   const std::array<Vec2<T>, L>& rw) {
  PointKinematics<T> pk;
  pk.p = Vec2<T>(q(0), q(1));
  pk.J.setZero();
  pk.J(0, 0) = T(1.0);
  pk.J(1, 1) = T(1.0);
  pk.jdot_v.setZero();
  for (int i = 0; i < L; ++i) {
    const int link = links[i];
    const Vec2<T> drw(-rw[i](1), rw[i](0));
    pk.p += rw[i];
    pk.J.col(2) += drw;
    if (link == kTrunk) pk.J.col(3) += -drw;
    if (link >= kThigh) pk.J.col(4) += -drw;
    if (link >= kCalf) pk.J.col(5) += -drw;
    pk.jdot_v -= rw[i] * (kin.omega[link] * kin.omega[link]);
  }
  return pk;
}

}  // namespace internal

// Kinematics at (q, v). q, v: (kNq).
//   alpha_foot = q2, alpha_calf = q2 - q_ankle, alpha_thigh = (q2 - q_knee) - q_ankle,
//   alpha_trunk = ((q2 - q_hip) - q_knee) - q_ankle (the sums of G row by row);
// one sin/cos pair per link; the vectors shared by several points (the knee
// R_calf (0, c), the hip R_thigh (0, b), the heel and toe on the foot) are
// rotated once.
template <typename T>
void ComputeKinematics(const RobotModel& model, const Vec6<T>& q, const Vec6<T>& v,
                       Kinematics<T>* kin) {
  using std::cos;
  using std::sin;
  const T zero = T(0.0);
  kin->alpha[kFoot] = zero + q(2);
  kin->alpha[kCalf] = (zero + q(2)) + -q(5);
  kin->alpha[kThigh] = ((zero + q(2)) + -q(4)) + -q(5);
  kin->alpha[kTrunk] = (((zero + q(2)) + -q(3)) + -q(4)) + -q(5);
  kin->omega[kFoot] = zero + v(2);
  kin->omega[kCalf] = (zero + v(2)) + -v(5);
  kin->omega[kThigh] = ((zero + v(2)) + -v(4)) + -v(5);
  kin->omega[kTrunk] = (((zero + v(2)) + -v(3)) + -v(4)) + -v(5);
  for (int l = 0; l < kNumLinks; ++l) {
    kin->cos_a[l] = cos(kin->alpha[l]);
    kin->sin_a[l] = sin(kin->alpha[l]);
  }
  const auto rot = [&](int link, double rx, double rz) {
    return internal::Rotate(kin->cos_a[link], kin->sin_a[link], rx, rz);
  };
  const auto& com = model.com_local_m;
  const Vec2<T> knee = rot(kCalf, 0.0, model.c_m), hip = rot(kThigh, 0.0, model.b_m);
  using internal::ChainPointFixed;
  kin->com[kFoot] = ChainPointFixed<T, 1>(*kin, q, {kFoot}, {rot(kFoot, com[kFoot][0], com[kFoot][1])});
  kin->com[kCalf] = ChainPointFixed<T, 1>(*kin, q, {kCalf}, {rot(kCalf, com[kCalf][0], com[kCalf][1])});
  kin->com[kThigh] = ChainPointFixed<T, 2>(*kin, q, {kCalf, kThigh},
                                           {knee, rot(kThigh, com[kThigh][0], com[kThigh][1])});
  kin->com[kTrunk] = ChainPointFixed<T, 3>(*kin, q, {kCalf, kThigh, kTrunk},
                                           {knee, hip, rot(kTrunk, com[kTrunk][0], com[kTrunk][1])});
  kin->heel = ChainPointFixed<T, 1>(*kin, q, {kFoot}, {rot(kFoot, -model.heel_m, -model.d_m)});
  kin->toe = ChainPointFixed<T, 1>(*kin, q, {kFoot}, {rot(kFoot, model.toe_m, -model.d_m)});
}

}  // namespace jumpsweep
