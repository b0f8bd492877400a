// What a simulated motion achieved (jump height, take-off, peaks, flights,
// ground clearance) and whether it counts as a result (MODEL.md §7).
// Double precision only.
#pragma once

#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/model/robot_model.h"
#include "engine/motor/motor.h"
#include "engine/sim/trajectory.h"

namespace jumpsweep {

// COM height (m) standing still in the zero configuration, for the model's masses.
double StandingComHeight(const RobotModel& model);

// One flight phase: a maximal run of steps with both normal impulses zero.
// It is a jump when it lasts at least FeasibilityLimits::min_flight_s and is
// entered with upward COM velocity; entered with downward (or zero) COM
// velocity it is unweighting (the robot lets itself fall: a countermovement).
struct Flight {
  double takeoff_time_s = 0;   // t of the first airborne step, s
  double duration_s = 0;       // airborne steps x h (to t_f if still airborne), s
  double takeoff_vz_mps = 0;   // COM vertical velocity at take-off, m/s
  bool jump = false;
  bool unweighting = false;
};

// A contact point landing: step k has a normal impulse at the point and
// step k - 1 had none. Its approach speed is the point's downward velocity
// at t_k, the last state before the impulse. With rigid contact and
// prescribed joints a landing at speed v takes an impulse ~ v that does not
// shrink with h, so the step's motor torque carries impulse/h: only a
// landing at (nearly) zero speed is a motion of the robot rather than of
// the time step (MODEL.md §7).
// An approach of heel or toe to the ground (MODEL.md §7): the point carries
// no impulse and is within FeasibilityLimits::touchdown_zone_m of the ground
// until its impulse starts (a touchdown) or it leaves the zone (a near miss).
struct Touchdown {
  double time_s = 0;              // t_k of the touchdown, or of leaving the zone, s
  int point = 0;                  // 0 heel, 1 toe
  bool contact = true;            // a touchdown (else a near miss)
  double approach_speed_mps = 0;  // fastest max(0, -v_n(t_k)) over the approach, m/s
  bool after_jump = false;        // a landing after the (last) jump's take-off
};

// Normalizations of the graded violation (Feasibility::violation) for the
// rules whose limit may be zero: the body clearance is graded 1 per this
// depth (m), an approach 1 per this speed over its limit (m/s).
inline constexpr double kClearanceScale_m = 0.01;
inline constexpr double kTouchdownScale_mps = 0.01;

struct Feasibility {
  bool feasible = true;
  std::vector<std::string> violations;  // one sentence each, with numbers
  // Graded violation: the sum over the §7 rules of how far each is broken,
  // normalized by its own limit (0 exactly when feasible; see summary.cpp).
  // A search ranks infeasible motions by it.
  double violation = 0;
  // Worst values relative to their limits (1 = at the limit). torque_ratio
  // is the motor scale the motion needs: max over steps and joints of |tau|
  // over the motors' bound in tau's direction at the step's joint speed (for
  // the box |tau| / tau_s), so the motion passes the torque rule with
  // motors.Scaled(s) for every s >= torque_ratio / 1.01; 1e9 where a motor
  // would have to drive past its no-load speed.
  double torque_ratio = 0, velocity_ratio = 0;
  double final_trunk_angle_deg = 0;
  double max_penetration_m = 0;
};

// The §7 rules and their tolerances (a run's limits.* keys set them; see
// RunSpec::limits in engine/spec/run_spec.h).
struct FeasibilityLimits {
  Motors motors;                      // the torque bound (engine/motor/motor.h)
  double velocity_radps = 20;
  double limit_slack = 1.01;          // tau within motors.Scaled(1.01), |qdot| <= 1.01 qdot_max
  double trunk_angle_deg = 10.0;      // |alpha_trunk(t_f)|
  double penetration_m = 0.002;
  double broad_min_height_ratio = 0.8;  // z_com(t_f) >= 0.8 z_stand (broad jump)
  bool broad = false;
  int jumps = 1;                      // exactly this many jumps (limits.jumps; -1: any)
  double min_flight_s = 0.020;        // a flight shorter than this is not a jump
  double body_clearance_m = 0.0;      // every non-contact body point z >= this (limits.body_clearance_m)
  // Every approach's speed <= touchdown_speed_mps at every step
  // (limits.touchdown_speed, m/s): an impact's impulse reaches the motors as
  // impulse/h, so a landing must be (nearly) at rest (MODEL.md §7).
  double touchdown_speed_mps = 1e-4;
  // A heel or toe without an impulse this close to the ground is approaching
  // it (limits.touchdown_zone_m), m: a near miss at one step is an impact at
  // another.
  double touchdown_zone_m = 1e-4;
  double step_drift = 0.01;           // |J(h/d) - J(h)| <= this x |J(h)| on the step ladder (limits.step_drift)
};

struct MotionSummary {
  bool simulated = true;        // the simulation reached t_f (tr.ok)
  std::string error;            // why not
  double standing_com_height_m = 0;
  double jump_height_m = 0;     // z_com(t_f) - z_stand
  double jump_distance_m = 0;   // x_com(t_f) - x_com(0)
  double performance = 0;       // the task's J_perf (height or distance), m
  double takeoff_time_s = -1;   // the (first) jump's take-off; -1: no jump
  std::array<double, 3> peak_torque_Nm{};        // max |tau_j|
  std::array<double, 3> peak_velocity_radps{};   // max_t |qdot_j(t)| on the spline (exact)
  std::array<double, 3> peak_velocity_time_s{};  // where
  double peak_normal_force_N = 0;                // max (heel + toe) normal force
  bool spring_engaged = false;
  double engage_time_s = -1, rest_length_m = 0;
  double peak_spring_tension_N = 0;
  double peak_spring_energy_J = 0;               // max T^2 / (2k) while engaged
  std::vector<Flight> flights;                   // in time order
  int jumps = 0, unweightings = 0;
  std::vector<Touchdown> touchdowns;             // in time order
  double max_touchdown_speed_mps = 0;
  // Lowest non-contact body point over the motion (ankle, knee, hip, trunk top).
  double min_clearance_m = 0;
  std::string min_clearance_point;
  double min_clearance_time_s = 0;
  Feasibility feasibility;
};

// {engaged, engage_time_s (null if never), rest_length_m, peak_tension_N, energy_stored_J}.
nlohmann::json SpringSummaryJson(const MotionSummary& s);
// [{takeoff_time_s, duration_s, takeoff_vz_mps, kind: jump|unweighting|hop}, ...].
nlohmann::json FlightsJson(const MotionSummary& s);
// [{time_s, point: heel|toe, approach_speed_mps, after_jump}, ...].
nlohmann::json TouchdownsJson(const MotionSummary& s);

// Heights (m) of the non-contact body points at configuration q: the ankle
// (the foot's top; the foot's other points are the sole between heel and
// toe, never lower than both), knee, hip (the trunk's lower end) and the
// trunk's top. A point at (0, L) in a link frame is at height z + L cos(alpha).
// Templated: the ridge walk linearizes the clearance rule with Jets.
template <typename T>
std::array<T, 4> BodyPointHeights(const RobotModel& m, const Vec6<T>& q) {
  using std::cos;
  const T a_calf = q(2) - q(5), a_thigh = a_calf - q(4), a_trunk = a_thigh - q(3);
  const T ankle = q(1);
  const T knee = ankle + m.c_m * cos(a_calf);
  const T hip = knee + m.b_m * cos(a_thigh);
  const T top = hip + m.a_m * cos(a_trunk);
  return {ankle, knee, hip, top};
}

// `describe` = false skips the violation sentences (the search's inner loop);
// everything else, the graded violation included, is the same.
MotionSummary Summarize(const FeasibilityLimits& limits, const RobotModel& model,
                        const Trajectory<double>& tr, bool describe = true);

}  // namespace jumpsweep
