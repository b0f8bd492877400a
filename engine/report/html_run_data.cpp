#include "engine/report/html_run_data.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "engine/report/format.h"
#include "engine/report/html_motion.h"
#include "engine/report/html_phase_timeline.h"
#include "engine/report/html_run_summary.h"
#include "engine/report/stored_value.h"

namespace jumpsweep::report {
namespace {

using nlohmann::json;

// The columns plotted (assets/report.js: which plot, its title, unit and
// legend) and those the figure is drawn from (stick_figure.h's MotionSample).
const char* const kColumns[] = {
    "q_hip_rad", "q_knee_rad", "q_ankle_rad", "tau_hip_Nm", "tau_knee_Nm", "tau_ankle_Nm",
    "power_hip_W", "power_knee_W", "power_ankle_W", "com_x_m", "com_z_m", "f_heel_n_N", "f_toe_n_N",
    "spring_tension_N", "x_m", "z_m", "alpha_foot_rad", "spring_engaged"};

}  // namespace

json EncodeSeries(const std::vector<double>& y) {
  double peak = 0;
  bool whole = true;
  for (double v : y) {
    if (!std::isfinite(v)) continue;
    peak = std::max(peak, std::fabs(v));
    whole = whole && v == std::round(v);
  }
  int e = whole || peak == 0 ? 0 : static_cast<int>(std::floor(std::log10(peak))) - (kPlotDigits - 1);
  // Coarser while every value stays exact (a time axis of 5 ms steps: ms).
  const auto exact_at = [&](int x) {
    const double u = std::pow(10.0, x);
    for (double v : y) {
      if (std::isfinite(v) && std::fabs(v / u - std::round(v / u)) > 1e-6) return false;
    }
    return true;
  };
  if (!whole) {
    while (e < 0 && exact_at(e + 1)) ++e;
  }
  const double unit = std::pow(10.0, e);
  std::string d;
  // 5 bits a character, low bits first.
  const auto put = [&d](unsigned long long z) {
    while (z >= 32) {
      d += kSeriesDigits[32 + (z & 31)];
      z >>= 5;
    }
    d += kSeriesDigits[z];
  };
  long long last = 0;
  size_t zeros = 0;  // zero steps not yet written
  const auto flush = [&] {
    if (zeros >= 3) {
      d += '~';
      put(zeros);
    } else {
      d.append(zeros, kSeriesDigits[0]);
    }
    zeros = 0;
  };
  for (double v : y) {
    if (!std::isfinite(v)) {
      flush();
      d += '.';
      continue;
    }
    const long long q = std::llround(v / unit);
    const long long step = q - last;
    last = q;
    if (step == 0) {
      ++zeros;
      continue;
    }
    flush();
    // Zigzag: 0, -1, 1, -2, ... as 0, 1, 2, 3, ...
    put(step >= 0 ? 2ULL * step : 2ULL * static_cast<unsigned long long>(-(step + 1)) + 1);
  }
  flush();
  return {{"e", e}, {"d", std::move(d)}};
}

json RunPageData(const store::ReportReads& reads, const std::string& key, const json& spec,
                 const store::Table& result) {
  std::vector<std::string> cols = {"t_s"};
  for (const char* c : kColumns) cols.push_back(c);
  const store::Table t = reads.SampleColumns(key, cols);
  if (t.rows.size() < 2) return nullptr;

  json data;
  data["label"] = RunLabel(spec);
  const double value = Number(ResultColumn(result, "performance_m"));
  data["value_m"] = std::isfinite(value) ? json(Fixed(value, 4)) : json();
  json series = json::object();
  for (size_t c = 0; c < cols.size(); ++c) {
    std::vector<double> y;
    y.reserve(t.rows.size());
    for (const auto& row : t.rows) y.push_back(Number(row[c]));
    if (c == 0) {
      data["t"] = EncodeSeries(y);
    } else {
      series[cols[c]] = EncodeSeries(y);
    }
  }
  data["series"] = std::move(series);

  const std::vector<MotionSample> samples = LoadMotionSamples(reads, key);
  data["figure"] = nullptr;
  if (samples.size() >= 2) {
    const RobotModel m = FigureModel(spec, Text(ResultColumn(result, "design_json")));
    const KeyFrames keys = FindKeyFrames(samples, Number(ResultColumn(result, "takeoff_time_s")));
    data["figure"] = MotionData(m, samples, keys);
  }
  data["phases"] = PhaseTimeline(reads, key, spec, Text(ResultColumn(result, "touchdowns_json")),
                                 Text(ResultColumn(result, "flights_json")));
  return data;
}

std::string RunLabel(const json& spec) {
  if (!spec.is_object()) return "";
  const std::string robot = spec.value("robot", "");
  std::string label = spec.value("task", "") + " " + robot;
  const auto number = [&spec](const char* k) {
    const auto it = spec.find(k);
    return it != spec.end() && it->is_number() ? Short(it->get<double>()) : std::string("?");
  };
  const auto design = spec.find("design");
  const bool codesign = design != spec.end() && design->is_object() && !design->empty();
  const bool spring_free = codesign && (design->contains("spring.stiffness") ||
                                        design->contains("spring.activation_angle_deg"));
  if (robot != "conventional" && !spring_free) {
    label += " k=" + number("spring.stiffness") + " θ0=" + number("spring.activation_angle_deg");
  }
  const auto masses = spec.find("masses");
  if (masses != spec.end() && *masses != "paper") {
    label += " masses " + (masses->is_string() ? masses->get<std::string>() : masses->dump());
  }
  if (codesign) label += " co-design";
  const auto seed = spec.find("seed");
  if (seed != spec.end() && *seed != 0) label += " seed " + seed->dump();
  return label;
}

std::string RunDataFile(const json& data) { return "jumpsweepRun(" + data.dump() + ");\n"; }

}  // namespace jumpsweep::report
