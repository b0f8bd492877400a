#include "engine/result/run_result.h"

#include <cmath>
#include <limits>

namespace jumpsweep {

std::vector<std::pair<std::string, double>> ResultScalars(const RunResult& r) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const MotionSummary& s = r.summary;
  auto opt = [&](bool have, double x) { return have ? x : nan; };
  return {
      {"jump_height_m", s.jump_height_m},
      {"jump_distance_m", s.jump_distance_m},
      // The run's value: the worst case for a robust run (then
      // nominal_performance_m is the nominal model's J_perf).
      {"performance_m", std::isnan(r.robust_performance) ? s.performance : r.robust_performance},
      {"nominal_performance_m", std::isnan(r.robust_performance) ? nan : s.performance},
      {"takeoff_time_s", opt(s.takeoff_time_s >= 0, s.takeoff_time_s)},
      {"peak_torque_hip_Nm", s.peak_torque_Nm[0]},
      {"peak_torque_knee_Nm", s.peak_torque_Nm[1]},
      {"peak_torque_ankle_Nm", s.peak_torque_Nm[2]},
      {"peak_velocity_hip_radps", s.peak_velocity_radps[0]},
      {"peak_velocity_knee_radps", s.peak_velocity_radps[1]},
      {"peak_velocity_ankle_radps", s.peak_velocity_radps[2]},
      {"peak_normal_force_N", s.peak_normal_force_N},
      {"spring_engaged", s.spring_engaged ? 1.0 : 0.0},
      {"engage_time_s", opt(s.spring_engaged, s.engage_time_s)},
      {"rest_length_m", opt(s.spring_engaged, s.rest_length_m)},
      {"peak_spring_tension_N", s.peak_spring_tension_N},
      {"peak_spring_energy_J", s.peak_spring_energy_J},
      {"final_trunk_angle_deg", s.feasibility.final_trunk_angle_deg},
      {"max_penetration_m", s.feasibility.max_penetration_m},
      {"torque_ratio", s.feasibility.torque_ratio},
      {"velocity_ratio", s.feasibility.velocity_ratio},
      {"jumps", static_cast<double>(s.jumps)},
      {"unweightings", static_cast<double>(s.unweightings)},
      {"min_clearance_m", s.min_clearance_m},
      {"max_touchdown_speed_mps", s.max_touchdown_speed_mps},
      {"step_drift", r.ladder.steps.empty() ? nan : r.ladder.drift},
      {"converged", r.ladder.steps.empty() ? nan : (r.converged ? 1.0 : 0.0)},
      {"objective", r.objective},
      {"best_start", static_cast<double>(r.best_start)},
  };
}

nlohmann::json DesignJson(const std::vector<std::pair<std::string, double>>& design) {
  if (design.empty()) return nullptr;
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, value] : design) j[name] = value;
  return j;
}

nlohmann::json LadderJson(const LadderJudgement& ladder) {
  nlohmann::json a = nlohmann::json::array();
  for (size_t i = 0; i < ladder.steps.size(); ++i) {
    const MotionSummary& m = ladder.steps[i];
    a.push_back({{"step", StepName(ladder.divisors[i])},
                 {"dt_s", ladder.dt_s[i]},
                 {"performance_m", m.performance},
                 {"feasible", m.feasibility.feasible},
                 {"peak_torque_Nm", m.peak_torque_Nm},
                 {"torque_ratio", m.feasibility.torque_ratio},
                 {"max_touchdown_speed_mps", m.max_touchdown_speed_mps},
                 {"final_trunk_angle_deg", m.feasibility.final_trunk_angle_deg},
                 {"violations", m.feasibility.violations}});
  }
  return a;
}

nlohmann::json StartToJson(const StartResult& s) {
  return {{"index", s.index},
          {"origin", OriginName(s.origin)},
          {"guess", s.guess},
          {"evaluations", s.evaluations},
          {"donor_key", s.donor_key.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.donor_key)},
          {"pass", s.pass},
          {"violation", s.violation},
          {"status", StatusName(s.status)},
          {"error", s.error},
          {"initial_cost", s.initial_cost},
          {"final_cost", s.final_cost},
          {"performance_m", s.performance},
          {"jump_height_m", s.jump_height_m},
          {"jump_distance_m", s.jump_distance_m},
          {"feasible", s.feasible},
          {"iterations", s.iterations},
          {"termination", s.termination},
          {"message", s.message},
          {"wall_time_s", s.wall_time_s},
          {"lcp_fallbacks", s.lcp_fallbacks},
          {"free_points", s.free_points},
          {"design", DesignJson(s.design)}};
}

nlohmann::json RunResultToJson(const RunResult& r, const RunSpec& spec) {
  nlohmann::json j;
  j["status"] = StatusName(r.status);
  j["error"] = r.error;
  for (const auto& [name, value] : ResultScalars(r)) {
    j[name] = std::isnan(value) ? nlohmann::json(nullptr) : nlohmann::json(value);
  }
  if (spec.task == Task::kVertical) j.erase("jump_distance_m");
  j["peak_torque_Nm"] = r.summary.peak_torque_Nm;
  j["peak_velocity_radps"] = r.summary.peak_velocity_radps;
  j["spring"] = SpringSummaryJson(r.summary);
  j["violations"] = r.summary.feasibility.violations;
  j["min_clearance_point"] = r.summary.min_clearance_point;
  j["flights"] = FlightsJson(r.summary);
  j["touchdowns"] = TouchdownsJson(r.summary);
  j["ladder"] = LadderJson(r.ladder);
  j["starts"] = nlohmann::json::array();
  for (const auto& s : r.starts) j["starts"].push_back(StartToJson(s));
  j["free_points"] = r.free_points;
  j["design"] = DesignJson(r.design);
  if (!r.worst_scenario.empty()) j["worst_scenario"] = r.worst_scenario;
  j["wall_time_s"] = r.wall_time_s;
  // The global stage's best feasible J_perf as it improved (not stored).
  j["search_progress"] = nlohmann::json::array();
  for (const auto& p : r.search_progress) {
    j["search_progress"].push_back({{"evaluations", p[0]}, {"wall_time_s", p[1]}, {"performance_m", p[2]}});
  }
  return j;
}

}  // namespace jumpsweep
