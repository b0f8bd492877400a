#include "engine/report/html_phase_timeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "engine/report/format.h"
#include "engine/report/html_run_summary.h"
#include "engine/report/stored_value.h"
#include "engine/store/stored_input.h"

namespace jumpsweep::report {
namespace {

using nlohmann::json;

// limits.* of a canonical spec per joint (one number or three), `fallback` when absent.
std::array<double, 3> PerJoint(const json& spec, const char* key, double fallback) {
  std::array<double, 3> v{fallback, fallback, fallback};
  const auto it = spec.is_object() ? spec.find(key) : spec.end();
  if (spec.is_object() && it != spec.end()) {
    if (it->is_number()) v.fill(it->get<double>());
    if (it->is_array() && it->size() == 3) {
      for (int j = 0; j < 3; ++j) {
        if ((*it)[j].is_number()) v[j] = (*it)[j].get<double>();
      }
    }
  }
  return v;
}

struct Band {
  std::string name, color;
  std::vector<bool> on;  // per step k: over [t_k, t_k+1)
};

// The result's flight (flights_json: {takeoff_time_s, duration_s,
// takeoff_vz_mps, kind}) taking off at `t_s` (within h/2), or null.
const json* FlightAt(const json& flights, double t_s, double h) {
  if (!flights.is_array()) return nullptr;
  for (const json& f : flights) {
    if (f.is_object() && f.contains("takeoff_time_s") && f["takeoff_time_s"].is_number() &&
        std::fabs(f["takeoff_time_s"].get<double>() - t_s) < h / 2) {
      return &f;
    }
  }
  return nullptr;
}

}  // namespace

double TorqueBound(double tau_s_Nm, bool linear, double no_load_speed_radps, double tau_Nm,
                   double qdot_radps) {
  if (!linear || !(no_load_speed_radps > 0) || tau_Nm * qdot_radps <= 0) return tau_s_Nm;
  return tau_s_Nm * std::max(0.0, 1 - std::fabs(qdot_radps) / no_load_speed_radps);
}

json PhaseTimeline(const store::ReportReads& reads, const std::string& key, const json& spec,
                   const std::string& touchdowns_json, const std::string& flights_json) {
  const store::Table t = reads.SampleColumns(
      key, {"t_s", "f_heel_n_N", "f_toe_n_N", "spring_engaged", "tau_hip_Nm", "tau_knee_Nm",
            "tau_ankle_Nm", "qd_hip_radps", "qd_knee_radps", "qd_ankle_radps"});
  if (t.rows.size() < 2) return nullptr;
  const size_t n = t.rows.size();
  std::vector<double> time(n);
  for (size_t k = 0; k < n; ++k) time[k] = Number(t.rows[k][0]);

  const std::string robot = spec.is_object() ? spec.value("robot", "") : "";
  const bool linear = spec.is_object() && spec.value("limits.motor", "box") == "linear";
  const std::array<double, 3> tau_s = TorqueLimits(spec);
  const std::array<double, 3> omega0 = PerJoint(spec, "limits.no_load_speed", 0);
  std::vector<Band> bands = {{"heel contact", "#8c564b", {}}, {"toe contact", "#9467bd", {}},
                             {"flight", "#17becf", {}}};
  if (robot != "conventional") bands.push_back({"spring engaged", "#2ca02c", {}});
  const char* const joints[3] = {"hip", "knee", "ankle"};
  for (const char* j : joints) bands.push_back({std::string(j) + " at torque limit", "#d62728", {}});
  for (size_t k = 0; k + 1 < n; ++k) {
    const auto& r = t.rows[k];
    const double heel = Number(r[1]), toe = Number(r[2]);
    size_t b = 0;
    bands[b++].on.push_back(heel > 0);
    bands[b++].on.push_back(toe > 0);
    bands[b++].on.push_back(heel == 0 && toe == 0);
    if (robot != "conventional") bands[b++].on.push_back(Number(r[3]) > 0.5);
    for (int j = 0; j < 3; ++j) {
      const double tau = Number(r[4 + j]), qd = Number(r[7 + j]);
      const double bound = TorqueBound(tau_s[j], linear, omega0[j], tau, std::isfinite(qd) ? qd : 0);
      bands[b++].on.push_back(std::isfinite(tau) && std::fabs(tau) >= kAtLimit * bound);
    }
  }

  const json flights = store::ParseStoredJsonOrDiscarded(flights_json);
  json out = {{"bands", json::array()}, {"touchdowns", json::array()}, {"linear_motor", linear}};
  for (const Band& band : bands) {
    json spans = json::array();
    const std::vector<bool>& on = band.on;
    for (size_t k = 0; k < on.size();) {
      if (!on[k]) {
        ++k;
        continue;
      }
      size_t e = k;
      while (e < on.size() && on[e]) ++e;  // steps k..e-1: [t_k, t_e)
      json span = {k, e};
      if (band.name == "flight") {
        if (const json* f = FlightAt(flights, time[k], time[1] - time[0])) {
          const bool jump = f->value("kind", "") == "jump";
          span.push_back(f->value("kind", std::string("?")) + ", take-off COM vz " +
                         Short(f->value("takeoff_vz_mps", NAN)) + " m/s");
          if (!jump) span.push_back("#9edae5");  // an unweighting: light
        }
      }
      spans.push_back(std::move(span));
      k = e;
    }
    out["bands"].push_back({{"name", band.name}, {"color", band.color}, {"spans", std::move(spans)}});
  }
  // Touchdowns (and near misses) on the heel and toe bands, with their
  // approach speed.
  const json td = store::ParseStoredJsonOrDiscarded(touchdowns_json);
  if (td.is_array()) {
    for (const json& e : td) {
      if (!e.is_object() || !e.contains("time_s") || !e["time_s"].is_number()) continue;
      const json v = e.contains("approach_speed_mps") && e["approach_speed_mps"].is_number()
                         ? e["approach_speed_mps"]
                         : json(nullptr);
      out["touchdowns"].push_back({{"point", e.value("point", "")},
                                   {"kind", e.value("kind", "touchdown")},
                                   {"t_s", e["time_s"]},
                                   {"approach_speed_mps", v}});
    }
  }
  return out;
}

}  // namespace jumpsweep::report
