#include "engine/report/html_run_page.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "engine/report/html_motion.h"
#include "engine/report/html_phase_timeline.h"
#include "engine/report/html_run_summary.h"
#include "engine/report/html_text.h"
#include "engine/report/svg_plot.h"
#include "engine/store/stored_input.h"
#include "engine/report/format.h"
#include "engine/result/status.h"

namespace jumpsweep::report {
namespace {

using nlohmann::json;

std::string Text(const store::Value& v) {
  return std::holds_alternative<std::nullptr_t>(v) ? "" : store::ValueToString(v);
}

double Number(const store::Value& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<int64_t>(&v)) return static_cast<double>(*i);
  return NAN;
}

// One stored value for reading: a real rounded to 4 significant digits with
// its full value in a tooltip; a long text (a JSON array or object, a list
// of violations) folded in a <details> block that wraps, its first words as
// the summary; anything else as it is. Escaped.
std::string ValueHtml(const store::Value& v) {
  if (const auto* d = std::get_if<double>(&v)) {
    char shown[32], full[40];
    std::snprintf(shown, sizeof shown, "%.4g", *d);
    std::snprintf(full, sizeof full, "%.17g", *d);
    if (std::string(shown) == full) return shown;
    return "<span title=\"" + std::string(full) + "\">" + shown + "</span>";
  }
  const std::string text = Text(v);
  constexpr size_t kLong = 80;  // characters: a run key (64) stays whole
  if (text.size() <= kLong) return HtmlEscape(text);
  const bool json_text = text[0] == '[' || text[0] == '{';
  std::string head = text.substr(0, 40);
  while (!head.empty() && (static_cast<unsigned char>(head.back()) & 0xC0) == 0x80) head.pop_back();
  if (!head.empty() && static_cast<unsigned char>(head.back()) >= 0xC0) head.pop_back();  // a cut UTF-8 lead byte
  return "<details><summary>" + HtmlEscape(head) + "… (" + std::to_string(text.size()) +
         " characters" + (json_text ? ", JSON" : "") + ")</summary><code class=\"long\">" +
         HtmlEscape(text) + "</code></details>";
}

// A query's rows as an HTML table (a header row, then one row per row).
std::string HtmlTable(const store::Table& t, const std::string& caption) {
  std::ostringstream out;
  out << "<table>\n<caption>" << HtmlEscape(caption) << "</caption>\n<thead><tr>";
  for (const auto& h : t.header) out << "<th scope=\"col\">" << HtmlEscape(h) << "</th>";
  out << "</tr></thead>\n<tbody>\n";
  for (const auto& row : t.rows) {
    out << "<tr>";
    for (const auto& v : row) out << "<td>" << ValueHtml(v) << "</td>";
    out << "</tr>\n";
  }
  return out.str() + "</tbody>\n</table>\n";
}

// A wide query's rows turned on their side: a row per column, a column per
// row (headed by the first column's values), so many fields still fit.
std::string TransposedTable(const store::Table& t, const std::string& caption) {
  std::ostringstream out;
  out << "<table>\n<caption>" << HtmlEscape(caption) << "</caption>\n<thead><tr><th scope=\"col\">"
      << (t.header.empty() ? "" : HtmlEscape(t.header[0])) << "</th>";
  for (const auto& row : t.rows) out << "<th scope=\"col\">" << HtmlEscape(Text(row[0])) << "</th>";
  out << "</tr></thead>\n<tbody>\n";
  for (size_t c = 1; c < t.header.size(); ++c) {
    out << "<tr><th scope=\"row\">" << HtmlEscape(t.header[c]) << "</th>";
    for (const auto& row : t.rows) out << "<td>" << ValueHtml(row[c]) << "</td>";
    out << "</tr>\n";
  }
  return out.str() + "</tbody>\n</table>\n";
}

// A single row as a two-column table (name, value), NULLs left out.
std::string KeyValueTable(const store::Table& t, const std::string& caption) {
  std::ostringstream out;
  out << "<table>\n<caption>" << HtmlEscape(caption) << "</caption>\n<tbody>\n";
  for (size_t c = 0; !t.rows.empty() && c < t.header.size(); ++c) {
    if (Text(t.rows[0][c]).empty()) continue;
    out << "<tr><th scope=\"row\">" << HtmlEscape(t.header[c]) << "</th><td>" << ValueHtml(t.rows[0][c])
        << "</td></tr>\n";
  }
  return out.str() + "</tbody>\n</table>\n";
}

// The plots of the stored time series: (title, y label, the columns plotted).
struct PlotDef {
  std::string title, y_label;
  std::vector<std::pair<std::string, std::string>> columns;  // (legend, samples column)
};

const std::vector<PlotDef>& Plots() {
  static const std::vector<PlotDef> plots = {
      {"Joint angles", "rad", {{"hip", "q_hip_rad"}, {"knee", "q_knee_rad"}, {"ankle", "q_ankle_rad"}}},
      {"Joint torques", "N m", {{"hip", "tau_hip_Nm"}, {"knee", "tau_knee_Nm"}, {"ankle", "tau_ankle_Nm"}}},
      {"Joint power", "W", {{"hip", "power_hip_W"}, {"knee", "power_knee_W"}, {"ankle", "power_ankle_W"}}},
      {"Centre of mass", "m", {{"x", "com_x_m"}, {"z", "com_z_m"}}},
      {"Contact normal forces", "N", {{"heel", "f_heel_n_N"}, {"toe", "f_toe_n_N"}}},
      {"Spring tension", "N", {{"tension", "spring_tension_N"}}},
  };
  return plots;
}

std::string TimeSeries(store::Store& store, const std::string& key) {
  std::vector<std::string> cols = {"t_s"};
  for (const PlotDef& p : Plots()) {
    for (const auto& c : p.columns) cols.push_back(c.second);
  }
  const store::Table t = store.SampleColumns(key, cols);
  if (t.rows.empty()) return "<p>No time series stored (the run has no feasible or closest motion).</p>\n";
  std::vector<double> time;
  for (const auto& row : t.rows) time.push_back(Number(row[0]));
  std::ostringstream out;
  size_t col = 1;
  for (const PlotDef& p : Plots()) {
    std::vector<Series> series;
    for (const auto& c : p.columns) {
      Series s{c.first, {}};
      for (const auto& row : t.rows) s.y.push_back(Number(row[col]));
      series.push_back(std::move(s));
      ++col;
    }
    const std::string svg = SvgLinePlot(p.title, "t (s)", p.y_label, time, series);
    std::string alt = p.title + " (" + p.y_label + ") against time over " +
                      std::to_string(t.rows.size()) + " samples:";
    for (const auto& c : p.columns) alt += " " + c.first;
    out << "<figure><img src=\"" << DataUri("image/svg+xml", svg) << "\" alt=\""
        << HtmlEscape(alt) << "\" width=\"480\" height=\"300\"><figcaption>" << HtmlEscape(p.title)
        << "</figcaption></figure>\n";
  }
  return out.str();
}

// The validation status in a sentence: not validated, or the torque-limited
// replay's verdict (performed or not, and why), or validated without it.
std::string ValidationStatus(store::Store& store, const std::string& key) {
  const int64_t n = store.ValidationRowCount(key);
  if (n == 0) {
    return "Not validated (no rows in the validation table).";
  }
  // The torque-limited replay's verdict: would the robot perform it?
  const store::Table verdict = store.LimitedReplayVerdict(key);
  if (verdict.rows.empty() || Text(verdict.rows[0][0]).empty()) {
    return "Validated (" + std::to_string(n) + " rows); no torque-limited replay verdict.";
  }
  const bool performed = Number(verdict.rows[0][0]) != 0;
  std::string s = "Torque-limited robot (MuJoCo replay with force-limited servos): <strong";
  s += performed ? "" : " class=\"mark\"";
  s += std::string(">") + (performed ? "performed" : "not performed") + "</strong>";
  if (!performed) s += " — " + HtmlEscape(Text(verdict.rows[0][1]));
  return s;
}

// The page's lead: the film strip of key frames and the animation.
std::string MotionSection(store::Store& store, const std::string& key, const json& spec,
                          const store::Table& result, bool feasible) {
  const std::vector<MotionSample> samples = LoadMotionSamples(store, key);
  if (samples.size() < 2) return "";
  const RobotModel m = FigureModel(spec, Text(ResultColumn(result, "design_json")));
  const KeyFrames keys = FindKeyFrames(samples, Number(ResultColumn(result, "takeoff_time_s")));
  std::ostringstream out;
  out << "<h2 id=\"motion\">The motion</h2>\n";
  if (!feasible) {
    out << "<p class=\"mark\">Not a feasible motion: the search's closest start, drawn as "
           "stored.</p>\n";
  }
  out << MotionFilmStrip(m, samples, keys) << MotionAnimation(m, samples);
  return out.str();
}

}  // namespace

std::string RenderRunPage(store::Store& store, const std::string& key) {
  const store::Table run = store.RunRecord(key);
  if (run.rows.empty()) throw std::invalid_argument("no run '" + key + "' in the database");
  const std::string status = Text(run.rows[0][1]);
  const bool ok = ParseRunStatus(status) == RunStatus::kOk;
  std::ostringstream body;
  body << "<p><a href=\"../index.html\">Back to the report</a></p>\n"
       << "<h1>Run " << HtmlEscape(Key12(key)) << "</h1>\n<p>Status: <strong"
       << (ok ? "" : " class=\"mark\"") << ">" << HtmlEscape(status) << "</strong>";
  if (!Text(run.rows[0][2]).empty()) body << " — " << HtmlEscape(Text(run.rows[0][2]));
  body << "</p>\n";

  const json j = store::ParseStoredJsonOrDiscarded(Text(run.rows[0][10]));
  const store::Table result = store.ResultRecord(key);
  body << RunSummaryCard(j, result, status, ValidationStatus(store, key))
       << MotionSection(store, key, j, result, ok);

  const store::Table sweeps = store.SweepMemberships(key);
  body << "<h2>Run</h2>\n";
  store::Table meta = run;
  meta.header.pop_back();
  meta.rows[0].pop_back();
  body << KeyValueTable(meta, "The run") << HtmlTable(sweeps, "Sweeps holding it");

  body << "<h2>Spec</h2>\n";
  store::Table spec;
  spec.header = {"key", "value"};
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) spec.rows.push_back({k, v.is_string() ? v.get<std::string>() : v.dump()});
  }
  body << HtmlTable(spec, "Resolved run keys (canonical spec)");

  body << "<h2>Result</h2>\n";
  if (result.rows.empty()) {
    body << "<p>No result stored.</p>\n";
  } else {
    body << KeyValueTable(result, std::string("The winner's scalars (") +
                                      (ok ? "feasible" : "not feasible") + ")");
  }

  body << "<h2>Search</h2>\n"
       << HtmlTable(store.StartRecords(key),
                    "Every start of the search, with its origin (global, local, polish, "
                    "cross-seed) and, for cross-seed rows, the donor run");

  body << "<h2 id=\"time-series\">Time series</h2>\n"
       << PhaseTimeline(store, key, j, Text(ResultColumn(result, "touchdowns_json")),
                        Text(ResultColumn(result, "flights_json")))
       << TimeSeries(store, key);

  const store::Table validation = store.ValidationSummary(key);
  body << "<h2>Validation</h2>\n";
  if (validation.rows.empty()) {
    body << "<p>Not validated (no rows in the validation table).</p>\n";
  } else {
    body << "<p>" << ValidationStatus(store, key) << "</p>\n";
    body << HtmlTable(validation, "Re-simulations of the stored optimum (jumpsweep validate)");
    const store::Table replays = store.ReplayRecords(key);
    if (!replays.rows.empty()) {
      body << TransposedTable(replays,
                        "MuJoCo replays: torque-limited (servo limit in N m) and unlimited; "
                        "tracking errors in deg, time at (limited) or beyond (unlimited) the "
                        "torque limit in s, peak contact forces in N, slip in mm, flights as "
                        "jumpsweep counts them, MuJoCo's step in s");
    }
  }
  return HtmlPage("jumpsweep run " + Key12(key), body.str());
}

}  // namespace jumpsweep::report
