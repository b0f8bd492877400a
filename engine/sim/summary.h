// What a simulated motion achieved (jump height, take-off, peaks, flights,
// ground clearance) and whether it counts as a result (MODEL.md §7).
// Double precision only.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/model/robot_model.h"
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

struct Feasibility {
  bool feasible = true;
  std::vector<std::string> violations;  // one sentence each, with numbers
  // Graded violation: the sum over the §7 rules of how far each is broken,
  // normalized by its own limit (0 exactly when feasible; see summary.cpp).
  // A search ranks infeasible motions by it.
  double violation = 0;
  // Worst values relative to their limits (1 = at the limit).
  double torque_ratio = 0, velocity_ratio = 0;
  double final_trunk_angle_deg = 0;
  double max_penetration_m = 0;
};

// The §7 rules and their tolerances (a run's limits.* keys set them; see
// LimitsOf in engine/spec/run_spec.h).
struct FeasibilityLimits {
  double torque_Nm = 20, velocity_radps = 20;
  double limit_slack = 1.01;          // |tau| <= 1.01 tau_max, |qdot| <= 1.01 qdot_max
  double trunk_angle_deg = 10.0;      // |alpha_trunk(t_f)|
  double penetration_m = 0.002;
  double broad_min_height_ratio = 0.8;  // z_com(t_f) >= 0.8 z_stand (broad jump)
  bool broad = false;
  int jumps = 1;                      // exactly this many jumps (limits.jumps; -1: any)
  double min_flight_s = 0.020;        // a flight shorter than this is not a jump
  double body_clearance_m = 0.0;      // every non-contact body point z >= this (limits.body_clearance_m)
};

struct MotionSummary {
  double standing_com_height_m = 0;
  double jump_height_m = 0;     // z_com(t_f) - z_stand
  double jump_distance_m = 0;   // x_com(t_f) - x_com(0)
  double performance = 0;       // the task's J_perf (height or distance), m
  double takeoff_time_s = -1;   // the (first) jump's take-off; -1: no jump
  std::array<double, 3> peak_torque_Nm{};        // max |tau_j|
  std::array<double, 3> peak_velocity_radps{};   // max |qdot_j|
  double peak_normal_force_N = 0;                // max (heel + toe) normal force
  bool spring_engaged = false;
  double engage_time_s = -1, rest_length_m = 0;
  double peak_spring_tension_N = 0;
  double peak_spring_energy_J = 0;               // max T^2 / (2k) while engaged
  std::vector<Flight> flights;                   // in time order
  int jumps = 0, unweightings = 0;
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

// `describe` = false skips the violation sentences (the search's inner loop);
// everything else, the graded violation included, is the same.
MotionSummary Summarize(const FeasibilityLimits& limits, const RobotModel& model,
                        const Trajectory<double>& tr, bool describe = true);

}  // namespace jumpsweep
