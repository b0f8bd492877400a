#include "engine/run/simulate_run.h"

#include <cmath>
#include <stdexcept>

#include "engine/result/run_result.h"
#include "engine/sim/summary.h"
#include "engine/search/initial_guess.h"
#include "engine/spec/run_motion.h"

namespace jumpsweep::run {

ChosenMotion ChooseMotion(const RunSpec& spec, const std::string& init) {
  if (spec.free_points) return {*spec.free_points, "free_points"};
  InitialGuess guess;
  try {
    guess = InitialGuessByName(init);
  } catch (const std::invalid_argument& e) {
    throw SpecError("init", e.what());
  }
  return {MakeInitialGuess(guess, spec.sim.layout, spec.sim.q_start, spec.sim.q_final), init};
}

SimulateInput ResolveSimulateInput(nlohmann::json keys) {
  SimulateInput in;
  if (keys.is_object() && keys.contains("init")) {
    if (!keys["init"].is_string()) throw SpecError("init", "must be linear, hold-extend or sequenced");
    in.init = keys["init"].get<std::string>();
    keys.erase("init");
    try {
      InitialGuessByName(in.init);
    } catch (const std::invalid_argument& e) {
      throw SpecError("init", e.what());
    }
  }
  in.spec = ResolveRunSpec(keys);
  return in;
}

int FreePointCount(const RunSpec& spec) { return 3 * spec.sim.layout.num_free; }

void CheckFreePoints(const RunSpec& spec, const std::vector<double>& free) {
  const int n = FreePointCount(spec);
  if (static_cast<int>(free.size()) != n) {
    throw SpecError("free_points", "expected " + std::to_string(n) + " values (3 joints x " +
                                       std::to_string(spec.sim.layout.num_free) +
                                       " free control points, joint-major, rad), got " +
                                       std::to_string(free.size()));
  }
  for (size_t i = 0; i < free.size(); ++i) {
    if (!std::isfinite(free[i])) {
      throw SpecError("free_points", "value " + std::to_string(i) + " is not a finite number");
    }
  }
}

SimulateOutput SimulateRun(const RunSpec& spec, const std::vector<double>& free) {
  CheckFreePoints(spec, free);
  return {SimulateMotion(spec, free), MotionJudge(spec).Judge(free)};
}

MotionVerdict JudgeRun(const RunSpec& spec, const std::vector<double>& free) {
  CheckFreePoints(spec, free);
  return MotionJudge(spec).Judge(free);
}

nlohmann::json SimulateSummaryJson(const SimulateOutput& out, const std::string& origin) {
  const MotionVerdict& v = out.verdict;
  const MotionSummary& s = out.at_h();
  nlohmann::json j;
  j["initial_guess"] = origin;
  j["feasible"] = v.feasible;
  j["violations"] = v.violations;
  j["feasible_at_h"] = s.feasibility.feasible;
  j["step_drift"] = v.nominal.drift;
  j["ladder"] = LadderJson(v.nominal);
  j["jump_height_m"] = s.jump_height_m;
  j["jump_distance_m"] = s.jump_distance_m;
  j["standing_com_height_m"] = s.standing_com_height_m;
  j["takeoff_time_s"] = s.takeoff_time_s < 0 ? nlohmann::json(nullptr) : nlohmann::json(s.takeoff_time_s);
  j["peak_torque_Nm"] = s.peak_torque_Nm;
  j["peak_velocity_radps"] = s.peak_velocity_radps;
  j["peak_normal_force_N"] = s.peak_normal_force_N;
  j["final_trunk_angle_deg"] = s.feasibility.final_trunk_angle_deg;
  j["max_penetration_m"] = s.feasibility.max_penetration_m;
  j["torque_ratio"] = s.feasibility.torque_ratio;  // the motor scale the motion needs (MODEL.md §7)
  j["velocity_ratio"] = s.feasibility.velocity_ratio;
  j["spring"] = SpringSummaryJson(s);
  j["jumps"] = s.jumps;
  j["unweightings"] = s.unweightings;
  j["flights"] = FlightsJson(s);
  j["touchdowns"] = TouchdownsJson(s);
  j["max_touchdown_speed_mps"] = s.max_touchdown_speed_mps;
  j["min_clearance_m"] = s.min_clearance_m;
  j["min_clearance_point"] = s.min_clearance_point;
  j["violation"] = s.feasibility.violation;
  return j;
}

}  // namespace jumpsweep::run
