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

namespace internal {

// Control points per joint that Simulate keeps in inline storage (no
// allocation); larger layouts go to the heap.
inline constexpr int kInlineCtrl = 24;

// The spring's engagement (MODEL.md §3), found once per motion on the knee
// spline: t* with q_knee(t*) = theta0 (s), located in double and carried to
// T by one Newton step (engine/sim/engagement.h), and the rest length
// l0 = l(q_knee(t*), q_ankle(t*)) (m). Sets tr->engages, engage_time_s and
// rest_length_m. Returns t*'s double value (the step at which the spring
// starts acting), or nullopt without a spring or when the knee never
// reaches theta0. ctrl[j]: joint j's n_ctrl control points (rad).
template <typename T>
std::optional<double> FindSpringEngagement(const RobotModel& model, const JointSplines& splines,
                                           const std::array<const T*, kNa>& ctrl, int n_ctrl,
                                           Trajectory<T>* tr) {
  if (!model.HasSpring()) return std::nullopt;
  // The knee's control points in double (inline storage for the usual layouts).
  std::array<double, kInlineCtrl> knee_inline;
  std::vector<double> knee_heap;
  double* knee = knee_inline.data();
  if (n_ctrl > kInlineCtrl) {
    knee_heap.resize(n_ctrl);
    knee = knee_heap.data();
  }
  for (int i = 0; i < n_ctrl; ++i) knee[i] = ScalarValue(ctrl[kKnee][i]);
  const std::optional<double> t_star =
      FindEngagementTime(splines, knee, model.spring.activation_angle_rad);
  if (t_star) {
    tr->engages = true;
    tr->engage_time_s = EngagementTimeT(splines.basis(), ctrl[kKnee],
                                        model.spring.activation_angle_rad, *t_star);
    const T qk = SplineAtTime(splines.basis(), ctrl[kKnee], *t_star, tr->engage_time_s);
    const T qa = SplineAtTime(splines.basis(), ctrl[kAnkle], *t_star, tr->engage_time_s);
    tr->rest_length_m = ComputeSpringLength(model, qk, qa).length;
  }
  return t_star;
}

// The spring's generalized force on the active joints (hip, knee, ankle) over
// step k, N m: tau_s = -(dl/dq_a) T, with the tension T = SpringTension(l, l0)
// (N) of the length l = l(q_k) (m) while the spring is engaged, and zero
// otherwise. Records l(q_k), the tension and the engagement of step k.
template <typename T>
Vec3<T> SpringTorque(const RobotModel& model, const Vec6<T>& q, bool engaged, int k,
                     Trajectory<T>* tr) {
  Vec3<T> tau_spring = Vec3<T>::Zero();
  const SpringState<T> spring = ComputeSpringLength(model, q(3 + kKnee), q(3 + kAnkle));
  tr->spring_length[k] = spring.length;
  tr->spring_tension[k] = T(0.0);
  if (engaged) {
    const T tension = SpringTension(model, spring.length, tr->rest_length_m);
    tr->spring_tension[k] = tension;
    tr->spring_engaged[k] = 1;
    tau_spring = -spring.dl_dqa * tension;
  }
  return tau_spring;
}

// Step 2 of the scheme without the contact impulse: the passive rows
//   M_pp dv_p = -h b_p - M_pa dv_a   (+ J^T p, added once p is known)
// solved by Cholesky of M_pp (3x3, SPD), and the contact problem's data.
template <typename T>
struct FreeVelocity {
  Vec3<T> vp_free;           // (3) v_p + dv_p without contact: (m/s, m/s, rad/s)
  Eigen::Matrix<T, 3, 4> A;  // (3 x 4) M_pp^-1 J^T: passive velocity per unit impulse
  Eigen::Matrix<T, 4, 4> D;  // (4 x 4) Delassus operator J M_pp^-1 J^T, m/s per N s
  Vec4<T> c;                 // (4) J vp_free: contact velocities without impulses, m/s
};

// The contact Jacobian J (4 x 3) is built here from kin: the normal (z) and
// tangential (x) rows of the heel and toe Jacobians, passive columns
// (x, z, alpha_foot). v: the state's velocities (6); dva: the prescribed
// change of the active velocities over the step, rad/s; h: the step, s.
template <typename T>
FreeVelocity<T> ComputeFreeVelocity(const Kinematics<T>& kin, const Dynamics<T>& dyn,
                                    const Vec6<T>& v, const Vec3<T>& dva, double h) {
  const Mat3<T> Mpp = dyn.M.template block<3, 3>(0, 0);
  const Mat3<T> Mpa = dyn.M.template block<3, 3>(0, 3);
  const Vec3<T> rhs = -dyn.b.template head<3>() * T(h) - Mpa * dva;
  Eigen::Matrix<T, 4, 3> Jc;  // rows: n heel, n toe, t heel, t toe (passive columns)
  Jc.row(0) = kin.heel.J.row(1).template head<3>();
  Jc.row(1) = kin.toe.J.row(1).template head<3>();
  Jc.row(2) = kin.heel.J.row(0).template head<3>();
  Jc.row(3) = kin.toe.J.row(0).template head<3>();
  FreeVelocity<T> f;
  if constexpr (std::is_same_v<T, double>) {
    const dense::Llt3 llt(Mpp);  // Eigen's LLT arithmetic, fixed-size kernels
    f.vp_free = v.template head<3>() + llt.Solve(rhs);
    f.A = llt.SolveBlock<4>(Jc.transpose());
  } else {
    const Eigen::LLT<Mat3<T>> llt(Mpp);
    f.vp_free = v.template head<3>() + llt.solve(rhs);
    f.A = llt.solve(Jc.transpose());
  }
  f.D = Jc * f.A;
  f.c = Jc * f.vp_free;
  return f;
}

// The events of the motion (MODEL.md §3, §4), updated after every step.
struct MotionEvents {
  int flight_start = -1;   // first step of the current flight phase, -1 in contact
  int longest_flight = 0;  // steps
  bool released = false;   // the spring was released (it never re-engages)
};

// The spring acts over step k (from t_k = k h, s) from the first step with
// t_k >= t* (to 1e-12 s, so that a t* on a grid time up to rounding counts)
// until it is released.
inline bool SpringEngaged(const std::optional<double>& t_star, const MotionEvents& ev, int k,
                          double h) {
  return t_star && !ev.released && k * h >= *t_star - 1e-12;
}

// After step k, airborne when both normal impulses are zero. Take-off: the
// start of the longest flight phase (a brief hop of the heel and toe early in
// the push-off is not the jump). Release: the first airborne step while
// engaged.
template <typename T>
void UpdateEvents(int k, bool airborne, bool engaged, MotionEvents* ev, Trajectory<T>* tr) {
  if (airborne) {
    if (ev->flight_start < 0) ev->flight_start = k;
    if (k - ev->flight_start + 1 > ev->longest_flight) {
      ev->longest_flight = k - ev->flight_start + 1;
      tr->takeoff_step = ev->flight_start;
    }
  } else {
    ev->flight_start = -1;
  }
  if (engaged && airborne) {
    ev->released = true;
    tr->release_step = k;
  }
}

}  // namespace internal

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
  const int n_ctrl = splines.layout().NumCtrl();
  std::array<T, kNa * internal::kInlineCtrl> ctrl_inline;
  std::vector<T> ctrl_heap;
  T* ctrl_all = ctrl_inline.data();
  if (n_ctrl > internal::kInlineCtrl) {
    ctrl_heap.resize(kNa * n_ctrl);
    ctrl_all = ctrl_heap.data();
  }
  const std::array<const T*, kNa> ctrl{ctrl_all, ctrl_all + n_ctrl, ctrl_all + 2 * n_ctrl};
  for (int j = 0; j < kNa; ++j) {
    splines.ControlPoints(j, settings.q_start, free, settings.q_final, ctrl_all + j * n_ctrl);
  }
  const std::optional<double> t_star =
      internal::FindSpringEngagement(model, splines, ctrl, n_ctrl, &tr);
  internal::MotionEvents events;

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
    const bool engaged = internal::SpringEngaged(t_star, events, k, h);
    const Vec3<T> tau_spring = internal::SpringTorque(model, q, engaged, k, &tr);

    // 1. Prescribed active velocity at t_{k+1}.
    Vec3<T> va_next;
    for (int j = 0; j < kNa; ++j) va_next(j) = splines.AtStep(ctrl[j], k + 1, 1);
    const Vec3<T> dva = va_next - v.template tail<3>();

    // 2. Free passive velocity and the Delassus operator.
    const internal::FreeVelocity<T> free_vel = internal::ComputeFreeVelocity(kin, dyn, v, dva, h);

    // 3. Contact impulses.
    const auto contact = contact::SolveContactLcp<T>(free_vel.D, free_vel.c, tr.gap[k], h,
                                                     settings.friction,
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
    const Vec3<T> vp_next = free_vel.vp_free + free_vel.A * p;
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
    internal::UpdateEvents(k, airborne, engaged, &events, &tr);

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
