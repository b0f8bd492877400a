// Time-stepping simulation of a prescribed active-joint motion (MODEL.md §4),
// templated on the scalar T (double for simulation, ceres::Jet for exact
// gradients with respect to the free spline control points).
//
// Scheme: velocity-level Stewart-Trinkle (1996) contact, with the passive
// (floating-base) rows written in momentum form. Step k -> k+1, h the step:
//   1. v_a' = qdot_a(t_{k+1}), q_a' = q_a(t_{k+1}) from the splines.
//   2. Predicted end configuration q~ = (q_p + h vbar~, q_a'), with the step's
//      mean passive velocity vbar~ = (3 v_p,k - v_p,k-1) / 2 (Adams-Bashforth
//      2, v_p,-1 = v_p,0), and velocity v~ = (2 v_p,k - v_p,k-1, v_a').
//   3. The passive coordinates (x, z) are cyclic (T does not depend on them)
//      and the angular momentum about the COM changes only by the moments of
//      the contact forces, so the centroidal momentum is propagated exactly:
//        P' = P_k - m g h e_z + sum_i p_i,  L' = L_k + sum_i (r_i - r_G) x p_i,
//      P_k = m J_com(q_k) v_k, L_k the angular momentum about the COM at k.
//      At q~ the passive generalized momenta are M_p(q~) v' =
//      (P', L' + (r_G - r_A) x P') (r_A the ankle), so
//        M_pp(q~) v_p' = pi(q~) - M_pa(q~) v_a' + J_p(q~)^T p,
//        pi = (P_x, P_z, L + (r_G - r_A) x P) of the impulse-free P, L.
//   4. p from the contact LCP at q~ (engine/contact/stewart_trinkle.h), the
//      normal rows biased by max(phi_k, 0)/h (a gap that closes within the
//      step closes at its end); a penetration is removed by projection (6).
//   5. q_p' = q_p + h (v_p,k + v_p') / 2 (the trapezoidal rule); q_a' exact.
//   6. A contact point below the ground at q' is lifted onto it by the
//      mass-weighted least change of q_p (positions only):
//        dq_p = A_r (D_rr + eps I)^-1 (-phi_r), A = M_pp^-1 J^T, D = J A at q~,
//      r the penetrating points (a velocity bias would leave the point moving
//      up after the correction: with the trapezoidal rule, a bounce).
//   7. tau_a = (ID(q_k, v_k) + ID(q~, v~)) / 2 - tau_s + I_r dv_a / h, ID(q, v) =
//      (M_aa dv_a + M_ap dv_p)/h + b_a(q, v) (contacts are on the foot, the
//      base, so they add nothing to the active rows): the trapezoid of the
//      inverse dynamics over the step, tau_s the trapezoid of the spring
//      torque (its values at t_k and t_{k+1}), and I_r the motors' reflected
//      rotor inertias (diagonal; they add to M_aa only, so the passive rows,
//      and the motion, do not change).
// Where this departs from the plain Stewart-Trinkle step (M, b and J at q_k,
// q_p' = q_p + h v_p', a phi/h bias), and why (measured, MODEL.md §4): with
// prescribed joints the plain step does not conserve the centroidal momentum
// in flight (the COM fell at 0.91 g on the default optimum at h = 5 ms) and
// its positions are first order, so a jump height at 5 ms overstated the
// h -> 0 limit by 6-13 %; this step keeps the flight ballistic to the
// prediction's O(h^2) and is second order in the positions.
// Spring: it acts over step k from the step that contains t* (t_{k+1} > t*)
// until it is released, after the first acting step with both normal
// impulses zero; no re-engagement. Its tension at t is k (l(q(t)) - l0) from
// t* on (0 before), recorded at t_k.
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
#include "engine/spline/speed_peaks.h"

namespace jumpsweep {

// Initial configuration: q_a = q_start, foot flat, heel at x = 0, v = 0.
template <typename T>
Vec6<T> InitialConfiguration(const RobotModel& model, const SimSettings& s) {
  Vec6<T> q;
  q << T(model.heel_m), T(model.d_m + s.initial_lift_m), T(0.0), T(s.q_start[0]), T(s.q_start[1]), T(s.q_start[2]);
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

// The exact peak of each joint velocity over the motion, from the spline's
// polynomial pieces (engine/spline/speed_peaks.h).
inline void RecordSpeedPeaks(const JointSplines& splines, const std::array<const double*, kNa>& ctrl,
                             Trajectory<double>* tr) {
  for (int j = 0; j < kNa; ++j) {
    const SpeedPeak peak = MaxSpeed(splines.basis(), ctrl[j]);
    tr->peak_velocity_radps[j] = std::abs(peak.velocity);
    tr->peak_velocity_time_s[j] = peak.time_s;
  }
}

// The spring's generalized force on the active joints (hip, knee, ankle) at
// joint angles (q_knee, q_ankle), N m: tau_s = -(dl/dq_a) T, with the tension
// T = SpringTension(l, l0) (N) of the length l (m) when `acting`, else zero.
template <typename T>
struct SpringLoad {
  T length;     // l, m
  T tension;    // N
  Vec3<T> tau;  // N m
};
template <typename T>
SpringLoad<T> SpringAt(const RobotModel& model, const T& q_knee, const T& q_ankle, bool acting,
                       const T& rest_length) {
  const SpringState<T> spring = ComputeSpringLength(model, q_knee, q_ankle);
  SpringLoad<T> load{spring.length, T(0.0), Vec3<T>::Zero()};
  if (acting) {
    load.tension = SpringTension(model, spring.length, rest_length);
    load.tau = -spring.dl_dqa * load.tension;
  }
  return load;
}

// The passive generalized momenta at the predicted end configuration q~
// without contact impulses (steps 2-3 of the scheme), (N s, N s, N m s):
//   pi = (P_x, P_z, L + (r_G(q~) - r_A(q~)) x P), P = m v_com,k - m g h e_z,
//   L = the angular momentum about the COM at k, r_A = (x~, z~) the ankle.
template <typename T>
Vec3<T> ImpulseFreeMomentum(const RobotModel& model, const Dynamics<T>& dyn_k,
                            const Dynamics<T>& dyn_end, const Vec6<T>& q_end, double h) {
  const double m = model.TotalMass();
  Vec2<T> P = dyn_k.com_vel * T(m);
  P(1) -= T(m * model.gravity_mps2 * h);
  const Vec2<T> d = dyn_end.com - Vec2<T>(q_end(0), q_end(1));
  return Vec3<T>(P(0), P(1), dyn_k.angmom_com + (d(0) * P(1) - d(1) * P(0)));
}

// Steps 3-4 without the contact impulse: the passive velocity after the step
//   M_pp v_p' = pi - M_pa v_a'   (+ J^T p, added once p is known)
// solved by Cholesky of M_pp (3x3, SPD), and the contact problem's data, all
// at the predicted end configuration (kin, dyn there).
template <typename T>
struct FreeVelocity {
  Vec3<T> vp_free;           // (3) v_p' without contact: (m/s, m/s, rad/s)
  Eigen::Matrix<T, 3, 4> A;  // (3 x 4) M_pp^-1 J^T: passive velocity per unit impulse
  Eigen::Matrix<T, 4, 4> D;  // (4 x 4) Delassus operator J M_pp^-1 J^T, m/s per N s
  Vec4<T> c;                 // (4) J vp_free: contact velocities without impulses, m/s
};

// The contact Jacobian J (4 x 3) is built here from kin: the normal (z) and
// tangential (x) rows of the heel and toe Jacobians, passive columns
// (x, z, alpha_foot). pi: the impulse-free passive momenta; va_next: the
// prescribed active velocities at t_{k+1}, rad/s.
template <typename T>
FreeVelocity<T> ComputeFreeVelocity(const Kinematics<T>& kin, const Dynamics<T>& dyn,
                                    const Vec3<T>& pi, const Vec3<T>& va_next) {
  const Mat3<T> Mpp = dyn.M.template block<3, 3>(0, 0);
  const Mat3<T> Mpa = dyn.M.template block<3, 3>(0, 3);
  const Vec3<T> rhs = pi - Mpa * va_next;
  Eigen::Matrix<T, 4, 3> Jc;  // rows: n heel, n toe, t heel, t toe (passive columns)
  Jc.row(0) = kin.heel.J.row(1).template head<3>();
  Jc.row(1) = kin.toe.J.row(1).template head<3>();
  Jc.row(2) = kin.heel.J.row(0).template head<3>();
  Jc.row(3) = kin.toe.J.row(0).template head<3>();
  FreeVelocity<T> f;
  if constexpr (std::is_same_v<T, double>) {
    const dense::Llt3 llt(Mpp);  // Eigen's LLT arithmetic, fixed-size kernels
    f.vp_free = llt.Solve(rhs);
    f.A = llt.SolveBlock<4>(Jc.transpose());
  } else {
    const Eigen::LLT<Mat3<T>> llt(Mpp);
    f.vp_free = llt.solve(rhs);
    f.A = llt.solve(Jc.transpose());
  }
  f.D = Jc * f.A;
  f.c = Jc * f.vp_free;
  return f;
}

// The inverse dynamics of the step at one end: (M_aa dv_a + M_ap dv_p)/h + b_a, N m.
template <typename T>
Vec3<T> StepInverseDynamics(const Dynamics<T>& dyn, const Vec3<T>& dva, const Vec3<T>& dvp,
                            double h) {
  const Mat3<T> Maa = dyn.M.template block<3, 3>(3, 3);
  const Mat3<T> Map = dyn.M.template block<3, 3>(3, 0);
  return (Maa * dva + Map * dvp) / T(h) + dyn.b.template tail<3>();
}

// Heights (m) of the heel and toe at the passive coordinates (x, z, alpha)
// of q: z + (R(alpha) r)_z for r = (-heel, -d), (toe, -d) in the foot frame.
template <typename T>
Vec2<T> ContactHeights(const RobotModel& model, const Vec6<T>& q) {
  using std::cos;
  using std::sin;
  const T c = cos(q(2)), s = sin(q(2));
  const double d = model.d_m;
  return Vec2<T>(q(1) + s * T(-model.heel_m) + c * T(-d), q(1) + s * T(model.toe_m) + c * T(-d));
}

// Step 6: lifts the penetrating contact points of q onto the ground along
// A = M_pp^-1 J^T (the least change of q_p in the metric of M_pp):
// dq_p = A_r (D_rr + eps I)^-1 (-phi_r), eps = 1e-6 tr(D_rr)/r. Linear in
// q_p's change, so a point is lifted to the ground to second order.
template <typename T>
void LiftOntoGround(const RobotModel& model, const FreeVelocity<T>& f, Vec6<T>* q) {
  const Vec2<T> phi = ContactHeights(model, *q);
  const bool heel = ScalarValue(phi(0)) < 0.0, toe = ScalarValue(phi(1)) < 0.0;
  if (!heel && !toe) return;
  if (heel && toe) {
    Eigen::Matrix<T, 2, 2> D = f.D.template block<2, 2>(0, 0);
    const T eps = (D(0, 0) + D(1, 1)) * T(0.5e-6);
    D(0, 0) += eps;
    D(1, 1) += eps;
    const T det = D(0, 0) * D(1, 1) - D(0, 1) * D(1, 0);
    const T l0 = (-phi(0) * D(1, 1) + phi(1) * D(0, 1)) / det;
    const T l1 = (-phi(1) * D(0, 0) + phi(0) * D(1, 0)) / det;
    q->template head<3>() += f.A.col(0) * l0 + f.A.col(1) * l1;
    return;
  }
  const int i = heel ? 0 : 1;
  const T lambda = -phi(i) / (f.D(i, i) * T(1.0 + 1e-6));
  q->template head<3>() += f.A.col(i) * lambda;
}

// The events of the motion (MODEL.md §3, §4), updated after every step.
struct MotionEvents {
  int flight_start = -1;   // first step of the current flight phase, -1 in contact
  int longest_flight = 0;  // steps
  bool released = false;   // the spring was released (it never re-engages)
};

// The spring acts over step k (from t_k = k h to t_{k+1}, s) from the step
// that contains t* (t_{k+1} > t*, to 1e-12 s) until it is released; its
// tension counts at t_k once t_k >= t* (so a t* on a grid time up to
// rounding counts there).
inline bool SpringActs(const std::optional<double>& t_star, const MotionEvents& ev, int k,
                       double h) {
  return t_star && !ev.released && (k + 1) * h > *t_star + 1e-12;
}
inline bool SpringTensed(const std::optional<double>& t_star, int k, double h) {
  return t_star && k * h >= *t_star - 1e-12;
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
  if constexpr (std::is_same_v<T, double>) internal::RecordSpeedPeaks(splines, ctrl, &tr);
  internal::MotionEvents events;

  Vec6<T> q = InitialConfiguration<T>(model, settings);
  Vec6<T> v = Vec6<T>::Zero();
  v(1) = T(settings.initial_vz_mps);
  Vec3<T> vp_prev = v.template head<3>();  // v_p,k-1 (v_p,0 at k = 0)
  Kinematics<T> kin, kin_end;
  Dynamics<T> dyn, dyn_end;
  // The contact LCP's basis from step to step (double only: the Jet path
  // keeps the cold Lemke solve, whose basis choice its derivatives follow).
  contact::LcpWarmStart<contact::kLcpSize> lcp_warm;
  contact::LcpWarmStart<contact::kLcpSize>* const lcp_warm_ptr =
      std::is_same_v<T, double> ? &lcp_warm : nullptr;
  auto record_state = [&](int k) {
    tr.q[k] = q;
    tr.v[k] = v;
    tr.gap[k] = Vec2<T>(kin.heel.p(1), kin.toe.p(1));
    tr.contact_vel[k] = Vec2<T>(kin.heel.J.row(1).dot(v), kin.toe.J.row(1).dot(v));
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

    // 1. Prescribed active motion at t_{k+1}.
    Vec3<T> va_next, qa_next;
    for (int j = 0; j < kNa; ++j) {
      va_next(j) = splines.AtStep(ctrl[j], k + 1, 1);
      qa_next(j) = splines.AtStep(ctrl[j], k + 1, 0);
    }
    const Vec3<T> dva = va_next - v.template tail<3>();

    // 2. Predicted end configuration and velocity.
    const Vec3<T> vp = v.template head<3>();
    Vec6<T> q_end, v_end;
    q_end.template head<3>() = q.template head<3>() + (vp * T(1.5) - vp_prev * T(0.5)) * T(h);
    q_end.template tail<3>() = qa_next;
    v_end.template head<3>() = vp * T(2.0) - vp_prev;
    v_end.template tail<3>() = va_next;
    ComputeKinematics(model, q_end, v_end, &kin_end);
    ComputeDynamics(model, kin_end, v_end, &dyn_end);

    // 3. Free passive velocity from the centroidal momentum, and the Delassus operator.
    const Vec3<T> pi = internal::ImpulseFreeMomentum(model, dyn, dyn_end, q_end, h);
    const internal::FreeVelocity<T> free_vel =
        internal::ComputeFreeVelocity(kin_end, dyn_end, pi, va_next);

    // 4. Contact impulses (gap bias max(phi_k, 0)/h).
    const Vec2<T> bias(ScalarValue(tr.gap[k](0)) > 0.0 ? tr.gap[k](0) : T(0.0),
                       ScalarValue(tr.gap[k](1)) > 0.0 ? tr.gap[k](1) : T(0.0));
    const auto contact = contact::SolveContactLcp<T>(free_vel.D, free_vel.c, bias, h,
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
    const Vec3<T> vp_next = free_vel.vp_free + free_vel.A * p;
    const Vec3<T> dvp = vp_next - vp;

    // 7. Motor torques over the step: the trapezoid of the inverse dynamics
    // and of the spring torque (values at t_k and t_{k+1}).
    const bool acting = internal::SpringActs(t_star, events, k, h);
    const internal::SpringLoad<T> spring_k = internal::SpringAt(
        model, q(3 + kKnee), q(3 + kAnkle), acting && internal::SpringTensed(t_star, k, h),
        tr.rest_length_m);
    const internal::SpringLoad<T> spring_end =
        internal::SpringAt(model, qa_next(kKnee), qa_next(kAnkle), acting, tr.rest_length_m);
    tr.spring_length[k] = spring_k.length;
    tr.spring_tension[k] = spring_k.tension;
    tr.spring_engaged[k] = acting ? 1 : 0;
    tr.tau[k] = (internal::StepInverseDynamics(dyn, dva, dvp, h) +
                 internal::StepInverseDynamics(dyn_end, dva, dvp, h) - spring_k.tau -
                 spring_end.tau) *
                T(0.5);
    // The motors' reflected rotor inertia I_r on the diagonal of M_aa (an
    // armature): tau_j += I_r,j dva_j / h, with the trajectory's own
    // discrete joint acceleration over the step.
    if (model.HasRotorInertia()) {
      for (int j = 0; j < kNa; ++j) tr.tau[k](j) += T(model.rotor_inertia_kgm2[j]) * dva(j) / T(h);
    }
    for (int j = 0; j < kNa; ++j) {
      tr.power[k](j) = tr.tau[k](j) * (v(3 + j) + va_next(j)) * T(0.5);
    }

    // Events: take-off, release.
    const bool airborne = ScalarValue(p(0)) == 0.0 && ScalarValue(p(1)) == 0.0;
    internal::UpdateEvents(k, airborne, acting, &events, &tr);

    // 5-6. Update: the trapezoidal rule for q_p, then no contact point below ground.
    vp_prev = vp;
    q.template head<3>() += (vp + vp_next) * T(0.5 * h);
    q.template tail<3>() = qa_next;
    v.template head<3>() = vp_next;
    v.template tail<3>() = va_next;
    internal::LiftOntoGround(model, free_vel, &q);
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
