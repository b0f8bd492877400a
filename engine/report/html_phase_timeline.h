// The run page's phase timeline, as data for assets/report.js (which draws
// it on the time axis of the time-series plots): one band each for heel
// contact and toe contact (normal force > 0 over the step; touchdowns marked
// with their approach speed), flight (both zero; a jump dark, an unweighting
// light, as the result's flights say), the spring engaged, and each joint at
// its torque limit. From the stored samples and result at full precision;
// no physics here.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "engine/store/report_reads.h"

namespace jumpsweep::report {

// A joint is at its torque limit over step k when |tau_k| >= 0.99 x its
// bound: limits.torque (the box, the paper's), or for limits.motor =
// "linear" the line tau_s (1 - |qdot_k| / omega_0) when driving (tau qdot >
// 0, qdot at t_k) and tau_s when braking, omega_0 = limits.no_load_speed
// (limits.power is not drawn). Returns the bound, N m.
double TorqueBound(double tau_s_Nm, bool linear, double no_load_speed_radps, double tau_Nm,
                   double qdot_radps);
inline constexpr double kAtLimit = 0.99;

// The timeline, null with fewer than 2 stored samples:
//   {"bands": [{"name", "color", "spans": [[k0, k1] or [k0, k1, note] or
//              [k0, k1, note, color], ...]}, ...],   steps k0..k1-1: [t_k0, t_k1)
//    "touchdowns": [{"point", "kind", "t_s", "approach_speed_mps"}, ...],
//    "linear_motor": bool}                            the torque bound's rule
// A flight's span notes its kind and take-off COM vz (an unweighting's also
// its light colour). `spec`: the canonical spec; `touchdowns_json`,
// `flights_json`: the result's ("" if none).
nlohmann::json PhaseTimeline(const store::ReportReads& reads, const std::string& key,
                             const nlohmann::json& spec, const std::string& touchdowns_json,
                             const std::string& flights_json);

}  // namespace jumpsweep::report
