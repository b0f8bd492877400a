#include "engine/report/validation_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "engine/report/format.h"
#include "engine/report/lookup.h"
#include "engine/report/paper_tables.h"
#include "engine/result/status.h"
#include "engine/store/stored_input.h"
#include "engine/store/validations.h"

namespace jumpsweep::report {
namespace {

using nlohmann::json;

// The validation tables, each of one paper table: its cells are that
// table's (TableCells, from its sweep file), in its order.
struct ValidationTable {
  std::string name, table, title;
};

const std::vector<ValidationTable>& ValidationTables() {
  static const std::vector<ValidationTable> tables = {
      {"validation3", "table3", "Validation of Table III (vertical jump, paper masses)"},
      {"validation4", "table4", "Validation of Table IV (biarticular, activation angle x stiffness)"},
      {"validation5", "table5", "Validation of Table V (biarticular, stiffness x activation angle)"},
      {"validation7", "table7", "Validation of Table VII (mass sets)"},
      {"validation8", "table8", "Validation of Table VIII (broad jump)"}};
  return tables;
}

const ValidationTable& ValidationTableOf(const std::string& name) {
  for (const ValidationTable& t : ValidationTables()) {
    if (t.name == name) return t;
  }
  throw std::invalid_argument("unknown validation table '" + name + "'");
}

// A cell's label: its robot, the spring's k (N/m) and θ0 (deg) unless it is
// conventional, a mass set other than the paper's, and "(broad)" on a
// conventional robot's broad jump (a spring robot's label does not say it).
std::string CellLabel(const CellSpec& c) {
  std::string label = c.robot;
  if (c.robot != "conventional") label += " k=" + Short(c.stiffness) + " theta0=" + Short(c.angle_deg);
  if (c.masses != "paper") label += " masses " + c.masses;
  if (c.robot == "conventional" && c.task == "broad") label += " (broad)";
  return label;
}

// One validation row as stored; `col` holds every column by name (the
// MuJoCo rows' columns of schema 10 among them).
struct VRow {
  std::string scenario, kind, status, error;
  bool ok = false;  // the replay reached t_f (status "ok")
  std::optional<double> performance_m, takeoff_time_s, feasible, source_m;
  json details;
  std::map<std::string, store::Value> col;
  std::optional<double> Num(const std::string& name) const {
    const auto it = col.find(name);
    return it == col.end() ? std::nullopt : store::ValueToDouble(it->second);
  }
  std::string Text(const std::string& name) const {
    const auto it = col.find(name);
    return it == col.end() ? "" : store::ValueToString(it->second);
  }
};

// "a, b, c" of three (or two) columns, `digits` decimals; "—" if any is missing.
std::string Joined(const VRow& r, const std::vector<std::string>& names, int digits);

std::string Num(std::optional<double> v, int digits = 4) {
  if (!v || !std::isfinite(*v)) return "—";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, *v);
  return buf;
}

std::string Rel(double v, double ref) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.2f%%", 100 * (v / ref - 1));
  return buf;
}

std::string Joined(const VRow& r, const std::vector<std::string>& names, int digits) {
  std::string out;
  for (const auto& n : names) {
    const auto v = r.Num(n);
    if (!v) return "—";
    out += (out.empty() ? "" : ", ") + Num(v, digits);
  }
  return out;
}

// The MuJoCo replay's figures (schema 10), one text per column of
// ReplayHeader(); all "—" for a row without them.
const std::vector<std::string>& ReplayHeader() {
  static const std::vector<std::string> h = {
      "value m (gap)", "tracking deg (hip, knee, ankle)", "at limit s (hip, knee, ankle)",
      "peak normal N (heel, toe)", "peak tangential N (heel, toe)", "slip mm (heel, toe)",
      "trunk at t_f deg", "flights (jumps, unweighting), touchdowns", "step us"};
  return h;
}

std::vector<std::string> ReplayFields(const VRow* r) {
  std::vector<std::string> f(ReplayHeader().size(), "—");
  if (!r) return f;
  if (!r->ok) {
    f[0] = store::ValidationStatusName(false);
    return f;
  }
  const auto gap = r->Num("performance_gap");
  f[0] = Num(r->performance_m);
  if (gap) {
    char buf[32];
    std::snprintf(buf, sizeof buf, " (%+.2f%%)", 100 * *gap);
    f[0] += buf;
  }
  f[1] = Joined(*r, {"tracking_error_hip_deg", "tracking_error_knee_deg", "tracking_error_ankle_deg"}, 3);
  f[2] = Joined(*r, {"at_limit_hip_s", "at_limit_knee_s", "at_limit_ankle_s"}, 3);
  f[3] = Joined(*r, {"peak_normal_heel_N", "peak_normal_toe_N"}, 1);
  f[4] = Joined(*r, {"peak_tangential_heel_N", "peak_tangential_toe_N"}, 1);
  f[5] = Joined(*r, {"slip_heel_mm", "slip_toe_mm"}, 2);
  f[6] = Num(r->Num("final_trunk_angle_deg"), 2);
  if (const auto fl = r->Num("flights")) {
    f[7] = Num(fl, 0) + " (" + Num(r->Num("jumps"), 0) + ", " + Num(r->Num("unweightings"), 0) +
           "), " + Num(r->Num("touchdowns"), 0);
  }
  if (const auto ts = r->Num("mujoco_timestep_s")) f[8] = Num(*ts * 1e6, 2);
  return f;
}

// A CSV or Markdown line of `cells`.
void Line(std::ostringstream& o, const std::vector<std::string>& cells, bool md) {
  for (size_t i = 0; i < cells.size(); ++i) {
    if (md) {
      o << "| " << cells[i] << " ";
    } else {
      std::string s = cells[i];
      if (s.find_first_of(",\"\n") != std::string::npos) {
        std::string q = "\"";
        for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
        s = q + "\"";
      }
      o << (i ? "," : "") << s;
    }
  }
  o << (md ? "|\n" : "\n");
}

void MdHeader(std::ostringstream& o, const std::vector<std::string>& header) {
  for (const auto& h : header) o << "| " << h << " ";
  o << "|\n";
  for (size_t i = 0; i < header.size(); ++i) o << "|---";
  o << "|\n";
}

}  // namespace

const std::vector<std::string>& ValidationTableNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const ValidationTable& t : ValidationTables()) n.push_back(t.name);
    return n;
  }();
  return names;
}

std::string RenderValidationReport(const store::ReportReads& reads, const std::string& table,
                                   const std::string& format, double drift_threshold,
                                   const std::string& sweeps_dir) {
  if (format != "md" && format != "csv") {
    throw std::invalid_argument("validation tables are md or csv, not '" + format + "'");
  }
  const ValidationTable& def = ValidationTableOf(table);
  const std::vector<CellSpec> cells = TableCells(def.table, LoadTableSweep(sweeps_dir, def.table));
  const std::vector<RunRow> runs = LoadRuns(reads);

  const bool md = format == "md";
  std::ostringstream o;
  const std::vector<std::string> header = {
      "cell", "run", "stored m", "h", "h/2", "h/4", "order p", "robust worst", "robust feasible",
      "MuJoCo limited", "MuJoCo unlimited", "MuJoCo take-off s", "MuJoCo torque RMS N m",
      "verdict", "flags"};
  // CSV: the replays' figures as further columns, limited then unlimited.
  std::vector<std::string> csv_header = header;
  for (const char* which : {"limited", "unlimited"}) {
    for (const auto& h : ReplayHeader()) csv_header.push_back(std::string(which) + " " + h);
  }
  if (md) {
    o << "## " << def.title << "\n\n";
    MdHeader(o, header);
  } else {
    Line(o, csv_header, false);
  }
  int flagged = 0, validated = 0, not_performed = 0, judged = 0;
  // The md replay table: (cell, replay, its figures).
  std::vector<std::vector<std::string>> replay_lines;
  for (const CellSpec& cell : cells) {
    const RunRow* run = FindCellRun(runs, cell);
    const std::string label = CellLabel(cell);
    std::vector<std::string> col(header.size(), "—");
    col[0] = label;
    std::vector<std::string> flags;
    const VRow* limited = nullptr;
    const VRow* unlimited = nullptr;
    std::map<std::string, VRow> v;
    if (!run) {
      flags.push_back("missing");
    } else {
      col[1] = run->key.substr(0, 12) + " (" + StatusName(run->status) + ")";
      col[2] = Num(run->performance_m);
      std::vector<const VRow*> robust;
      const store::Table rows = reads.ValidationRecords(run->key);
      for (const auto& row : rows.rows) {
        VRow r;
        for (size_t c = 0; c < rows.header.size(); ++c) r.col[rows.header[c]] = row[c];
        r.scenario = r.Text("scenario");
        r.kind = r.Text("kind");
        r.status = r.Text("status");
        r.ok = store::IsValidationOk(r.status);
        r.error = r.Text("error");
        r.performance_m = r.Num("performance_m");
        r.takeoff_time_s = r.Num("takeoff_time_s");
        r.feasible = r.Num("feasible");
        r.source_m = r.Num("source_performance_m");
        r.details = store::ParseStoredJsonOrDiscarded(r.Text("details_json"));
        v[r.scenario] = std::move(r);
      }
      for (const auto& [name, r] : v) {
        if (r.kind == "robust") robust.push_back(&r);
      }
      if (v.count("mujoco-limited")) limited = &v["mujoco-limited"];
      if (v.count("mujoco")) unlimited = &v["mujoco"];
      if (v.empty()) {
        flags.push_back("not validated");
      } else {
        ++validated;
        const VRow* nominal = v.count("nominal") ? &v["nominal"] : nullptr;
        if (nominal && run->performance_m && nominal->source_m &&
            std::fabs(*nominal->source_m - *run->performance_m) > 1e-9) {
          flags.push_back("stale (value changed since validation)");
        }
        const auto step = [&](const char* name) -> std::string {
          if (!v.count(name)) return "—";
          const VRow& r = v[name];
          if (!r.ok) return std::string(store::ValidationStatusName(false));
          std::string s = Num(r.performance_m);
          if (nominal && nominal->performance_m && std::string(name) != "nominal") {
            s += " (" + Rel(*r.performance_m, *nominal->performance_m) + ")";
          }
          if (r.feasible && *r.feasible == 0) s += " infeasible";
          return s;
        };
        col[3] = step("nominal");
        col[4] = step("dt/2");
        col[5] = step("dt/4");
        if (v.count("dt/2") && v.count("dt/4") && nominal && nominal->performance_m &&
            v["dt/2"].performance_m && v["dt/4"].performance_m) {
          const double a = *nominal->performance_m, b = *v["dt/2"].performance_m,
                       c = *v["dt/4"].performance_m;
          const double ratio = (a - b) / (b - c);
          col[6] = ratio > 0 && std::isfinite(ratio) ? Num(std::log2(ratio), 2) : "—";
          if (std::fabs(c / a - 1) > drift_threshold) flags.push_back("h/4 drift " + Rel(c, a));
        }
        if (!robust.empty()) {
          const VRow* worst = nullptr;
          int infeasible = 0;
          double ratio = 0;  // the largest peak torque over the limit
          for (const VRow* r : robust) {
            ratio = std::max(ratio, r->details.value("torque_ratio", 0.0));
            if (!r->ok || !r->feasible || *r->feasible == 0) ++infeasible;
            if (r->performance_m && (!worst || *r->performance_m < *worst->performance_m)) worst = r;
          }
          if (worst) {
            col[7] = Num(worst->performance_m) + " (" + worst->scenario;
            if (nominal && nominal->performance_m) col[7] += ", " + Rel(*worst->performance_m, *nominal->performance_m);
            col[7] += ")";
          }
          col[8] = infeasible ? std::to_string(robust.size() - infeasible) + "/" + std::to_string(robust.size())
                              : "all " + std::to_string(robust.size());
          if (infeasible) {
            std::string names;
            for (const VRow* r : robust) {
              if (!r->ok || !r->feasible || *r->feasible == 0) names += (names.empty() ? "" : " ") + r->scenario;
            }
            col[8] += " (infeasible: " + names + ")";
          }
          col[8] += "; torque up to " + Num(ratio, 3) + "x";
        }
        // The replays: value and gap to the value they are judged against
        // (the stored value; rows before schema 10: jumpsweep at h).
        const auto replay_value = [&](const VRow* m, const char* name) -> std::string {
          if (!m) return "—";
          if (!m->ok) {
            flags.push_back(std::string(name) + " failed: " + m->error);
            return store::ValidationStatusName(false);
          }
          std::optional<double> ref = m->Num("comparison_performance_m");
          if (!ref && nominal) ref = nominal->performance_m;
          if (!m->performance_m || !ref) return Num(m->performance_m);
          if (std::fabs(*m->performance_m / *ref - 1) > drift_threshold) {
            flags.push_back(std::string(name) + " " + Rel(*m->performance_m, *ref));
          }
          return Num(m->performance_m) + " (" + Rel(*m->performance_m, *ref) + ")";
        };
        col[9] = replay_value(limited, "MuJoCo limited");
        col[10] = replay_value(unlimited, "MuJoCo unlimited");
        if (unlimited && unlimited->ok) {
          const json& d = unlimited->details;
          const auto js_to = d.value("jumpsweep_takeoff_time_s", json());
          col[11] = Num(unlimited->takeoff_time_s, 4) + " vs " + (js_to.is_number() ? Num(js_to.get<double>(), 4) : "—");
          if (d.contains("torque_rms_diff_Nm")) {
            const auto& t = d["torque_rms_diff_Nm"];
            col[12] = Num(t[0].get<double>(), 2) + ", " + Num(t[1].get<double>(), 2) + ", " + Num(t[2].get<double>(), 2);
          }
          if (d.contains("torque_rms_diff_h4_Nm") && d["torque_rms_diff_h4_Nm"].is_array()) {
            const auto& t = d["torque_rms_diff_h4_Nm"];
            col[12] += " (h/4: " + Num(t[0].get<double>(), 2) + ", " + Num(t[1].get<double>(), 2) + ", " + Num(t[2].get<double>(), 2) + ")";
          }
        }
        if (limited && limited->Num("performed")) {
          ++judged;
          if (*limited->Num("performed") != 0) {
            col[13] = "performed";
          } else {
            ++not_performed;
            col[13] = "NOT PERFORMED: " + limited->Text("verdict");
          }
        } else if (!v.empty()) {
          col[13] = "not judged (no torque-limited replay)";
        }
      }
    }
    if (!flags.empty()) ++flagged;
    std::string f;
    for (const auto& s : flags) f += (f.empty() ? "" : "; ") + s;
    col[14] = f;
    if (md) {
      Line(o, col, true);
      for (const auto& [name, r] : {std::pair<const char*, const VRow*>{"limited", limited},
                                    std::pair<const char*, const VRow*>{"unlimited", unlimited}}) {
        if (!r) continue;
        std::vector<std::string> line = {label, name};
        if (r->Num("servo_torque_limit_Nm")) line[1] += " (" + Num(r->Num("servo_torque_limit_Nm"), 2) + " N m)";
        for (auto& x : ReplayFields(r)) line.push_back(x);
        replay_lines.push_back(std::move(line));
      }
    } else {
      std::vector<std::string> line = col;
      for (const VRow* r : {limited, unlimited}) {
        for (auto& x : ReplayFields(r)) line.push_back(x);
      }
      Line(o, line, false);
    }
  }
  if (md) {
    char thr[32];
    std::snprintf(thr, sizeof thr, "%.3g%%", 100 * drift_threshold);
    o << "\n" << validated << " of " << cells.size() << " cells validated; " << flagged
      << " flagged (relative change above " << thr
      << " at h/4 or in MuJoCo, or missing, stale, failed); " << not_performed << " of " << judged
      << " judged not performed by the torque-limited robot. Values are the task performance in m "
         "(jump height, or distance for the broad jump); step percentages are relative to the "
         "re-simulation at the run's own h, MuJoCo's to the run's stored value. Order p = "
         "log2((J(h) - J(h/2)) / (J(h/2) - J(h/4))), 1 for first-order time stepping. Robust "
         "worst: the lowest performance over friction 0.4/0.8, each link mass +-5 %, stiffness "
         "+-10 % and activation angle +-2 deg (springs only); robust feasible: scenarios feasible "
         "by MODEL.md section 7. MuJoCo limited / unlimited: the motion replayed with joint servos "
         "force-limited at the motor's limit, or unlimited, on MuJoCo's soft contact "
         "(docs/validation.md); its torque RMS is the unlimited replay's RMS difference to jumpsweep's "
         "torques (hip, knee, ankle). Verdict: performed when the limited replay tracks every "
         "joint within the stated error, ends within 10 deg of upright and reaches the stored "
         "value within the stated fraction.\n";
    if (!replay_lines.empty()) {
      o << "\n### MuJoCo replays\n\n";
      std::vector<std::string> h = {"cell", "servos"};
      for (const auto& x : ReplayHeader()) h.push_back(x);
      MdHeader(o, h);
      for (const auto& line : replay_lines) Line(o, line, true);
      o << "\nTracking: the largest |q - q_ref| per joint over the motion. At limit: time the "
           "servo torque is at the motor's limit (limited) or beyond it (unlimited). Slip: the "
           "distance the foot slides at each contact point while it carries load. Flights and "
           "touchdowns as jumpsweep counts them (MODEL.md section 7, on its grid of h). Step: "
           "MuJoCo's step, halved until the value changed by less than the tolerance.\n";
    }
  }
  return o.str();
}

}  // namespace jumpsweep::report
