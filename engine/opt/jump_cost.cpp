// The only translation unit that evaluates the cost with Jets (the Jet
// simulation itself is instantiated once, in engine/sim/simulate_jet.cpp).
#include "engine/opt/jump_cost.h"

#include <utility>

#include "engine/model/robot_model.h"
#include "engine/sim/simulate_double.h"
#include "engine/sim/simulate_jet.h"
#include "engine/sim/summary.h"
#include "engine/spline/speed_peaks.h"

namespace jumpsweep {

JumpCostLayout MakeJumpCostLayout(const JumpCostParams& spec) {
  JumpCostLayout l;
  l.num_params = 3 * spec.sim.layout.num_free;
  l.torque_offset = 4;
  l.velocity_offset = l.torque_offset + 6 * spec.sim.NumSteps();
  const BSplineBasis basis(JointSplines::kDegree, spec.sim.layout.NumCtrl(), spec.sim.t_final_s);
  l.speed_slots = MaxSpeedCriticalTimes(basis);
  const int velocity_rows = spec.velocity_on == VelocityOn::kSpline
                                ? l.speed_slots                     // where |qdot| can peak
                                : spec.sim.layout.NumCtrl() - 1;    // derivative control points
  l.touchdown_offset = l.velocity_offset + 3 * 2 * velocity_rows;
  l.bound_offset = l.touchdown_offset + 2 * spec.sim.NumSteps();
  l.num_residuals = l.bound_offset + l.num_params;
  return l;
}

JumpCost::JumpCost(JumpCostParams params, const RobotModel& model, const JointSplines& splines)
    : spec_(std::move(params)),
      model_(model),
      splines_(splines),
      layout_(MakeJumpCostLayout(spec_)),
      standing_com_z_m_(StandingComHeight(model)) {}

template <typename T>
bool JumpCost::operator()(T const* const* params, T* r) const {
  // Project onto the joint limits; the excess is penalized below.
  const int n = layout_.num_params, F = spec_.sim.layout.num_free;
  const auto &lo = kJointLower, &hi = kJointUpper;
  std::vector<T> projected(n);
  for (int i = 0; i < n; ++i) {
    const T& x = params[0][i];
    projected[i] = x < T(lo[i / F]) ? T(lo[i / F]) : (x > T(hi[i / F]) ? T(hi[i / F]) : x);
    r[layout_.bound_offset + i] = (x - projected[i]) * kBoundWeight;
  }
  const T* free = projected.data();
  const Weights& w = spec_.weights;
  Trajectory<T> tr;
  Simulate<T>(model_, spec_.sim, splines_, free, &tr);
  if (!tr.ok) return false;
  auto excess = [](const T& x) { return x > T(0.0) ? x : T(0.0); };
  const int N = tr.num_steps;
  const Vec2<T>& com_f = tr.com[N];
  const T drift = com_f(0) - tr.com[0](0);
  if (spec_.task == Task::kVertical) {
    r[0] = (T(1.0) - (com_f(1) - T(standing_com_z_m_))) * w.performance;
    r[3] = drift * w.drift;
  } else {
    r[0] = (T(2.0) - drift) * w.performance;
    r[3] = excess(T(0.85 * standing_com_z_m_) - com_f(1)) * w.height;
  }
  r[1] = tr.trunk_angle[N] * w.posture;
  r[2] = tr.trunk_rate[N] * w.rate;
  // Torques within the motors' range at the step's mean joint speed (the
  // box's range does not depend on it).
  const Motors& motors = spec_.motors;
  const bool box = motors.IsBox();
  T* rt = r + layout_.torque_offset;
  for (int k = 0; k < N; ++k) {
    for (int j = 0; j < 3; ++j) {
      const T& tau = tr.tau[k](j);
      if (box) {
        const double tau_max = motors.torque_Nm[j];
        *rt++ = excess(tau - T(tau_max)) * w.torque;
        *rt++ = excess(T(-tau_max) - tau) * w.torque;
      } else {
        const T omega = (tr.v[k](3 + j) + tr.v[k + 1](3 + j)) * T(0.5);
        const TorqueBounds<T> b = TorqueRange(motors, j, omega);
        *rt++ = excess(tau - b.upper) * w.torque;
        *rt++ = excess(b.lower - tau) * w.torque;
      }
    }
  }
  const double v_max = spec_.velocity_limit_radps;
  T* rv = r + layout_.velocity_offset;
  if (spec_.velocity_on == VelocityOn::kSpline) {
    // qdot_j where |qdot_j| can peak on the continuous spline: what §7 judges.
    for (int j = 0; j < 3; ++j) {
      const std::vector<T> ctrl = splines_.ControlPoints(j, spec_.sim.q_start, free, spec_.sim.q_final);
      std::vector<double> ctrl_d(ctrl.size());
      for (size_t i = 0; i < ctrl.size(); ++i) ctrl_d[i] = ScalarValue(ctrl[i]);
      const std::vector<double> times = SpeedCriticalTimes(splines_.basis(), ctrl_d.data());
      for (int slot = 0; slot < layout_.speed_slots; ++slot) {
        if (slot < static_cast<int>(times.size())) {
          const T qd = splines_.basis().Value(ctrl, times[slot], 1);
          *rv++ = excess(qd - T(v_max)) * w.velocity;
          *rv++ = excess(T(-v_max) - qd) * w.velocity;
        } else {
          *rv++ = T(0.0);
          *rv++ = T(0.0);
        }
      }
    }
  } else {
    for (int j = 0; j < 3; ++j) {
      const std::vector<T> ctrl = splines_.ControlPoints(j, spec_.sim.q_start, free, spec_.sim.q_final);
      for (const T& q : splines_.basis().DerivativeControlPoints(ctrl)) {
        *rv++ = excess(q - T(v_max)) * w.velocity;
        *rv++ = excess(T(-v_max) - q) * w.velocity;
      }
    }
  }
  // Approaches (§7): at step k a point is approaching when it has no impulse
  // and is within the touchdown zone, or when its impulse starts (a
  // touchdown); its downward speed is bounded by v_td (heel n at 0, toe n at 2).
  T* rd = r + layout_.touchdown_offset;
  const double v_td = spec_.touchdown_speed_mps;
  for (int k = 0; k < N; ++k) {
    for (int i = 0; i < 2; ++i) {
      const bool free = ScalarValue(tr.impulse[k](2 * i)) == 0.0;
      const bool touchdown = k > 0 && !free && ScalarValue(tr.impulse[k - 1](2 * i)) == 0.0;
      const bool near = k > 0 && free && ScalarValue(tr.gap[k](i)) < spec_.touchdown_zone_m;
      *rd++ = touchdown || near ? excess(-tr.contact_vel[k](i) - T(v_td)) * w.touchdown : T(0.0);
    }
  }
  return true;
}

template bool JumpCost::operator()<double>(double const* const*, double*) const;
template bool JumpCost::operator()<Jet>(Jet const* const*, Jet*) const;

}  // namespace jumpsweep
