// Time-stepping simulation of a prescribed active-joint motion (MODEL.md §4),
// templated on the scalar T (double for simulation, ceres::Jet for exact
// gradients with respect to the free spline control points).
//
// Scheme: velocity-level Stewart-Trinkle (1996) with Anitescu-Potra (1997)
// position correction. Step k -> k+1, everything evaluated at (q_k, v_k):
//   1. v_a' = qdot_a(t_{k+1}) from the splines; dv_a = v_a' - v_a.
//   2. M_pp dv_p = h (-b_p + Q_s,p) - M_pa dv_a + J_p^T p   (passive rows)
//   3. p from the contact LCP (engine/contact/stewart_trinkle.h).
//   4. v_p' = v_p + dv_p; q_p' = q_p + h v_p'; q_a' = q_a(t_{k+1}) exactly.
//   5. tau_a = (M_aa dv_a + M_ap dv_p)/h + b_a - Q_s,a  (contacts are on the
//      foot, the base, so they add nothing to the active rows).
// Spring: engaged from the first step with t_k >= t* (tension evaluated at
// q_k, so T = k (l(q_k) - l0) is continuous in t*), released after the first
// engaged step with both normal impulses zero; no re-engagement.
#pragma once

#include <Eigen/Cholesky>
#include <cmath>
#include <optional>
#include <sstream>
#include <type_traits>
#include <vector>

#include "engine/common/scalar.h"
#include "engine/common/small_dense.h"
#include "engine/contact/stewart_trinkle.h"
#include "engine/dynamics/dynamics.h"
#include "engine/dynamics/spring.h"
#include "engine/sim/engagement.h"
#include "engine/sim/sim_settings.h"
#include "engine/sim/trajectory.h"

namespace jumpsweep {

// Initial configuration: q_a = q_start, foot flat, heel at x = 0, v = 0.
template <typename T>
Vec6<T> InitialConfiguration(const RobotModel& model, const SimSettings& s) {
  Vec6<T> q;
  q << T(model.e_m / 2), T(model.d_m + s.initial_lift_m), T(0.0), T(s.q_start[0]), T(s.q_start[1]), T(s.q_start[2]);
  return q;
}

// Simulates the motion whose free control points are `free` (3 x num_free,
// joint-major). `splines` must match `settings` (layout, t_final, steps).
template <typename T>
void Simulate(const RobotModel& model, const SimSettings& settings, const JointSplines& splines,
              const T* free, Trajectory<T>* out) {
  using std::isfinite;
  const int N = splines.num_steps();
  const double h = splines.dt();
  Trajectory<T>& tr = *out;
  tr.Reset(N, h);

  // Joint control points (joint j at ctrl[j * n_ctrl]), in inline storage for
  // the usual layouts, and the spring's engagement time t*.
  constexpr int kInlineCtrl = 24;
  const int n_ctrl = splines.layout().NumCtrl();
  std::array<T, kNa * kInlineCtrl> ctrl_inline;
  std::vector<T> ctrl_heap;
  T* ctrl_all = ctrl_inline.data();
  if (n_ctrl > kInlineCtrl) {
    ctrl_heap.resize(kNa * n_ctrl);
    ctrl_all = ctrl_heap.data();
  }
  const std::array<const T*, kNa> ctrl{ctrl_all, ctrl_all + n_ctrl, ctrl_all + 2 * n_ctrl};
  for (int j = 0; j < kNa; ++j) {
    splines.ControlPoints(j, settings.q_start, free, settings.q_final, ctrl_all + j * n_ctrl);
  }
  std::optional<double> t_star;
  if (model.HasSpring()) {
    std::array<double, kInlineCtrl> knee_inline;
    std::vector<double> knee_heap;
    double* knee = knee_inline.data();
    if (n_ctrl > kInlineCtrl) {
      knee_heap.resize(n_ctrl);
      knee = knee_heap.data();
    }
    for (int i = 0; i < n_ctrl; ++i) knee[i] = ScalarValue(ctrl[kKnee][i]);
    t_star = FindEngagementTime(splines, knee, model.spring.activation_angle_rad);
  }
  if (t_star) {
    tr.engages = true;
    tr.engage_time_s = EngagementTimeT(splines.basis(), ctrl[kKnee],
                                       model.spring.activation_angle_rad, *t_star);
    const T qk = SplineAtTime(splines.basis(), ctrl[kKnee], *t_star, tr.engage_time_s);
    const T qa = SplineAtTime(splines.basis(), ctrl[kAnkle], *t_star, tr.engage_time_s);
    tr.rest_length_m = ComputeSpringLength(model, qk, qa).length;
  }
  bool released = false;
  int flight_start = -1, longest_flight = 0;  // steps

  Vec6<T> q = InitialConfiguration<T>(model, settings);
  Vec6<T> v = Vec6<T>::Zero();
  v(1) = T(settings.initial_vz_mps);
  Kinematics<T> kin;
  Dynamics<T> dyn;
  // The contact LCP's basis from step to step (double only: the Jet path
  // keeps the cold Lemke solve, whose basis choice its derivatives follow).
  contact::LcpWarmStart<contact::kLcpSize> lcp_warm;
  contact::LcpWarmStart<contact::kLcpSize>* const lcp_warm_ptr =
      std::is_same_v<T, double> ? &lcp_warm : nullptr;
  auto record_state = [&](int k) {
    tr.q[k] = q;
    tr.v[k] = v;
    tr.gap[k] = Vec2<T>(kin.heel.p(1), kin.toe.p(1));
    tr.com[k] = dyn.com;
    tr.com_vel[k] = dyn.com_vel;
    tr.angmom[k] = dyn.angmom_com;
    tr.trunk_angle[k] = kin.alpha[kTrunk];
    tr.trunk_rate[k] = kin.omega[kTrunk];
  };
  auto fail = [&](int k, const std::string& why) {
    tr.ok = false;
    tr.failed_step = k;
    std::ostringstream msg;
    msg << "step " << k << " (t = " << k * h << " s): " << why;
    tr.error = msg.str();
  };

  for (int k = 0; k < N; ++k) {
    ComputeKinematics(model, q, v, &kin);
    ComputeDynamics(model, kin, v, &dyn);
    record_state(k);

    // Spring generalized force (joint torques only).
    Vec3<T> tau_spring = Vec3<T>::Zero();
    const SpringState<T> spring = ComputeSpringLength(model, q(3 + kKnee), q(3 + kAnkle));
    tr.spring_length[k] = spring.length;
    tr.spring_tension[k] = T(0.0);
    const bool engaged = t_star && !released && k * h >= *t_star - 1e-12;
    if (engaged) {
      const T tension = SpringTension(model, spring.length, tr.rest_length_m);
      tr.spring_tension[k] = tension;
      tr.spring_engaged[k] = 1;
      tau_spring = -spring.dl_dqa * tension;
    }

    // 1. Prescribed active velocity at t_{k+1}.
    Vec3<T> va_next;
    for (int j = 0; j < kNa; ++j) va_next(j) = splines.AtStep(ctrl[j], k + 1, 1);
    const Vec3<T> dva = va_next - v.template tail<3>();

    // 2. Free passive velocity and the Delassus operator.
    const Mat3<T> Mpp = dyn.M.template block<3, 3>(0, 0);
    const Mat3<T> Mpa = dyn.M.template block<3, 3>(0, 3);
    const Vec3<T> rhs = -dyn.b.template head<3>() * T(h) - Mpa * dva;
    Eigen::Matrix<T, 4, 3> Jc;  // rows: n heel, n toe, t heel, t toe (passive columns)
    Jc.row(0) = kin.heel.J.row(1).template head<3>();
    Jc.row(1) = kin.toe.J.row(1).template head<3>();
    Jc.row(2) = kin.heel.J.row(0).template head<3>();
    Jc.row(3) = kin.toe.J.row(0).template head<3>();
    Vec3<T> vp_free;
    Eigen::Matrix<T, 3, 4> A;  // M_pp^-1 J^T
    if constexpr (std::is_same_v<T, double>) {
      const dense::Llt3 llt(Mpp);  // Eigen's LLT arithmetic, fixed-size kernels
      vp_free = v.template head<3>() + llt.Solve(rhs);
      A = llt.SolveBlock<4>(Jc.transpose());
    } else {
      const Eigen::LLT<Mat3<T>> llt(Mpp);
      vp_free = v.template head<3>() + llt.solve(rhs);
      A = llt.solve(Jc.transpose());
    }
    const Eigen::Matrix<T, 4, 4> D = Jc * A;
    const Vec4<T> c = Jc * vp_free;

    // 3. Contact impulses.
    const auto contact = contact::SolveContactLcp<T>(D, c, tr.gap[k], h, settings.friction,
                                                     settings.delassus_regularization,
                                                     settings.lcp, lcp_warm_ptr);
    if (!contact.trivial) {
      ++tr.lcp_solves;
      if (contact.fallback) ++tr.lcp_fallbacks;
      tr.lcp_max_pivots = std::max(tr.lcp_max_pivots, contact.info.pivots);
      tr.lcp_max_complementarity =
          std::max(tr.lcp_max_complementarity, contact.info.complementarity);
    }
    if (contact.info.status != contact::LcpStatus::kSolved) {
      fail(k, std::string("contact LCP not solved: ") + contact::LcpStatusName(contact.info.status));
      return;
    }
    const Vec4<T>& p = contact.impulse;
    tr.impulse[k] = Vec4<T>(p(0), p(2), p(1), p(3));  // (heel n, heel t, toe n, toe t)

    // 4. Update.
    const Vec3<T> vp_next = vp_free + A * p;
    const Vec3<T> dvp = vp_next - v.template head<3>();

    // 5. Motor torques over the step.
    const Mat3<T> Maa = dyn.M.template block<3, 3>(3, 3);
    const Mat3<T> Map = dyn.M.template block<3, 3>(3, 0);
    tr.tau[k] = (Maa * dva + Map * dvp) / T(h) + dyn.b.template tail<3>() - tau_spring;
    for (int j = 0; j < kNa; ++j) {
      tr.power[k](j) = tr.tau[k](j) * (v(3 + j) + va_next(j)) * T(0.5);
    }

    // Events: take-off, release.
    const bool airborne = ScalarValue(p(0)) == 0.0 && ScalarValue(p(1)) == 0.0;
    // Take-off: the start of the longest flight phase (a brief hop of the
    // heel and toe early in the push-off is not the jump).
    if (airborne) {
      if (flight_start < 0) flight_start = k;
      if (k - flight_start + 1 > longest_flight) {
        longest_flight = k - flight_start + 1;
        tr.takeoff_step = flight_start;
      }
    } else {
      flight_start = -1;
    }
    if (engaged && airborne) {
      released = true;
      tr.release_step = k;
    }

    v.template head<3>() = vp_next;
    v.template tail<3>() = va_next;
    q.template head<3>() += vp_next * T(h);
    for (int j = 0; j < kNa; ++j) q(3 + j) = splines.AtStep(ctrl[j], k + 1, 0);
    if (!isfinite(ScalarValue(q(0))) || !isfinite(ScalarValue(q(1))) ||
        !isfinite(ScalarValue(v(0))) || !isfinite(ScalarValue(v(1)))) {
      fail(k, "state is not finite");
      return;
    }
  }
  ComputeKinematics(model, q, v, &kin);
  ComputeDynamics(model, kin, v, &dyn);
  record_state(N);
}

}  // namespace jumpsweep
