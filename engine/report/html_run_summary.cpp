#include "engine/report/html_run_summary.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "engine/report/format.h"
#include "engine/report/html_codesign.h"
#include "engine/report/html_text.h"
#include "engine/report/stored_value.h"
#include "engine/store/stored_input.h"
#include "engine/result/status.h"

namespace jumpsweep::report {
namespace {

using nlohmann::json;

// `v` with `digits` decimals, its full value in a tooltip.
std::string Rounded(double v, int digits) {
  char full[40];
  std::snprintf(full, sizeof full, "%.17g", v);
  return "<span title=\"" + std::string(full) + "\">" + Fixed(v, digits) + "</span>";
}

std::string Row(const std::string& name, const std::string& html) {
  return "<tr><th>" + HtmlEscape(name) + "</th><td>" + html + "</td></tr>\n";
}

}  // namespace

store::Value ResultColumn(const store::Table& result, const std::string& name) {
  for (size_t c = 0; !result.rows.empty() && c < result.header.size(); ++c) {
    if (result.header[c] == name) return result.rows[0][c];
  }
  return nullptr;
}

const std::vector<std::string>& CardColumns() {
  static const std::vector<std::string> columns = {
      "performance_m",         "takeoff_time_s",        "peak_torque_hip_Nm",
      "peak_torque_knee_Nm",   "peak_torque_ankle_Nm",  "spring_engaged",
      "engage_time_s",         "peak_spring_tension_N", "peak_spring_energy_J",
      "torque_ratio",          "violations_json",       "jumps",
      "design_json"};
  return columns;
}

std::array<double, 3> TorqueLimits(const json& spec) {
  std::array<double, 3> lim{20, 20, 20};
  const auto it = spec.is_object() ? spec.find("limits.torque") : spec.end();
  if (spec.is_object() && it != spec.end()) {
    if (it->is_number()) lim.fill(it->get<double>());
    if (it->is_array() && it->size() == 3 && (*it)[0].is_number() && (*it)[1].is_number() &&
        (*it)[2].is_number()) {
      for (int j = 0; j < 3; ++j) lim[j] = (*it)[j].get<double>();
    }
  }
  return lim;
}

std::string RunSummaryCard(const json& spec, const store::Table& result, const std::string& status,
                           const std::string& validation) {
  const std::string task = spec.is_object() ? spec.value("task", "") : "";
  const char* what = task == "broad" ? "jump distance" : task == "vertical" ? "jump height" : "performance";
  std::ostringstream out;
  out << "<section class=\"card\" id=\"summary\">\n<table class=\"card\">\n<caption>Summary</caption>\n<tbody>\n";
  const double value = Number(ResultColumn(result, "performance_m"));
  if (std::isfinite(value)) {
    char full[40];
    std::snprintf(full, sizeof full, "%.17g", value);
    out << Row(std::string("value: ") + what + " (m)",
               "<strong class=\"card-value\" data-value-m=\"" + std::string(full) + "\" title=\"" +
                   full + "\">" + Fixed(value, 4) + "</strong>");
  } else {
    out << Row("value", "none stored");
  }
  std::string feasible = ParseRunStatus(status) == RunStatus::kOk ? "feasible" : "<span class=\"mark\">not feasible</span>";
  const json violations = store::ParseStoredJsonOrDiscarded(Text(ResultColumn(result, "violations_json")));
  if (violations.is_array() && !violations.empty()) {
    feasible += "<ul class=\"violations\">";
    for (const auto& v : violations) feasible += "<li>" + HtmlEscape(v.is_string() ? v.get<std::string>() : v.dump()) + "</li>";
    feasible += "</ul>";
  }
  out << Row("feasibility (" + HtmlEscape(status) + ")", feasible);

  // Peak |tau| per joint against the limit (judged with 1 % slack, MODEL.md §7).
  const std::array<double, 3> limit = TorqueLimits(spec);
  const bool linear = spec.is_object() && spec.value("limits.motor", "box") == "linear";
  std::string torques;
  const char* const joints[3] = {"hip", "knee", "ankle"};
  for (int j = 0; j < 3; ++j) {
    const double peak = Number(ResultColumn(result, std::string("peak_torque_") + joints[j] + "_Nm"));
    if (!std::isfinite(peak)) continue;
    const bool at = peak >= 0.99 * limit[j];
    torques += std::string(torques.empty() ? "" : "; ") + joints[j] + " " + Rounded(peak, 2) + " / " +
               Short(limit[j]) + " N m (" + (at ? "<strong>" : "") + Fixed(100 * peak / limit[j], 0) +
               " %" + (at ? "</strong>" : "") + ")";
  }
  const double ratio = Number(ResultColumn(result, "torque_ratio"));
  if (std::isfinite(ratio)) {
    torques += std::string(torques.empty() ? "" : "; ") + "worst |tau| / bound " + Rounded(ratio, 3);
  }
  out << Row(linear ? "peak |torque| / stall torque (linear motor)" : "peak |torque| / limit",
             torques.empty() ? "none stored" : torques);

  if (spec.is_object() && spec.value("robot", "") == "conventional") {
    out << Row("spring", "none (conventional robot)");
  } else if (Number(ResultColumn(result, "spring_engaged")) > 0.5) {
    out << Row("spring", "engaged at t = " + Rounded(Number(ResultColumn(result, "engage_time_s")), 3) +
                             " s; peak tension " +
                             Rounded(Number(ResultColumn(result, "peak_spring_tension_N")), 1) +
                             " N, peak energy " +
                             Rounded(Number(ResultColumn(result, "peak_spring_energy_J")), 4) + " J");
  } else {
    out << Row("spring", result.rows.empty() ? "none stored" : "never engaged");
  }
  const double takeoff = Number(ResultColumn(result, "takeoff_time_s"));
  const double jumps = Number(ResultColumn(result, "jumps"));
  if (std::isfinite(jumps)) {
    out << Row("flight", Short(jumps) + " jump(s)" +
                             (std::isfinite(takeoff) ? ", take-off at t = " + Rounded(takeoff, 3) + " s" : ""));
  }
  // A co-design run's winning design (results.design_json), in the keys' units.
  const auto design = spec.is_object() ? spec.find("design") : spec.end();
  if (spec.is_object() && design != spec.end() && design->is_object() && !design->empty()) {
    const std::string values =
        DesignHtml(store::ParseStoredJsonOrDiscarded(Text(ResultColumn(result, "design_json"))));
    out << Row("design (co-design: the winner's free keys)",
               values.empty() ? "none stored" : "<span class=\"card-design\">" + values + "</span>");
  }
  out << Row("validation", validation);
  out << "</tbody>\n</table>\n</section>\n";
  return out.str();
}

}  // namespace jumpsweep::report
