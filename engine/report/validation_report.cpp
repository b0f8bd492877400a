#include "engine/report/validation_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace jumpsweep::report {
namespace {

using nlohmann::json;

constexpr double kAny = std::numeric_limits<double>::quiet_NaN();

// The spec values of one cell (as the paper tables find theirs).
struct Cell {
  std::string label;
  std::string task, robot, masses;
  double stiffness = kAny, angle_deg = kAny;  // kAny: not compared (conventional)
};

struct TableDef {
  std::string title;
  std::vector<Cell> cells;
};

TableDef Define(const std::string& table) {
  TableDef t;
  const auto spring = [](const std::string& robot, double k, double a, const std::string& masses,
                         const std::string& task = "vertical") {
    std::ostringstream label;
    label << robot << " k=" << k << " theta0=" << a;
    if (masses != "paper") label << " masses " << masses;
    return Cell{label.str(), task, robot, masses, k, a};
  };
  if (table == "validation3") {
    t.title = "Validation of Table III (vertical jump, paper masses)";
    t.cells = {{"conventional", "vertical", "conventional", "paper"},
               spring("monoarticular", 10000, -90, "paper"),
               spring("biarticular", 10000, -90, "paper")};
  } else if (table == "validation4") {
    t.title = "Validation of Table IV (biarticular, activation angle x stiffness)";
    for (double a : {-70, -80, -90, -100, -110})
      for (double k : {5000, 10000, 15000}) t.cells.push_back(spring("biarticular", k, a, "paper"));
  } else if (table == "validation5") {
    t.title = "Validation of Table V (biarticular, stiffness x activation angle)";
    for (double k : {5000, 7000, 9000, 11000, 13000})
      for (double a : {-80, -90, -100}) t.cells.push_back(spring("biarticular", k, a, "paper"));
  } else if (table == "validation7") {
    t.title = "Validation of Table VII (mass sets)";
    for (const char* m : {"I", "II", "III", "IV", "V"}) {
      t.cells.push_back({std::string("conventional masses ") + m, "vertical", "conventional", m});
      t.cells.push_back(spring("biarticular", 10000, -90, m));
    }
  } else if (table == "validation8") {
    t.title = "Validation of Table VIII (broad jump)";
    t.cells = {{"conventional (broad)", "broad", "conventional", "paper"},
               spring("biarticular", 5000, -80, "paper", "broad")};
  } else {
    throw std::invalid_argument("unknown validation table '" + table + "'");
  }
  return t;
}

std::optional<double> AsDouble(const store::Value& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<int64_t>(&v)) return static_cast<double>(*i);
  return std::nullopt;
}

std::string AsText(const store::Value& v) {
  return std::holds_alternative<std::nullptr_t>(v) ? "" : store::ValueToString(v);
}

struct RunRow {
  std::string key, status;
  json spec;
  double finished_at = 0;
  std::optional<double> value_m;  // results.performance_m
};

bool Matches(const RunRow& r, const Cell& c) {
  const auto text = [&](const char* key, const std::string& want) {
    const auto it = r.spec.find(key);
    return it != r.spec.end() && it->is_string() && it->get<std::string>() == want;
  };
  const auto number = [&](const char* key, double want) {
    if (std::isnan(want)) return true;
    const auto it = r.spec.find(key);
    return it != r.spec.end() && it->is_number() && std::fabs(it->get<double>() - want) < 1e-9;
  };
  return text("task", c.task) && text("robot", c.robot) && text("masses", c.masses) &&
         number("spring.stiffness", c.stiffness) &&
         number("spring.activation_angle_deg", c.angle_deg);
}

int StatusRank(const std::string& s) {
  return s == "ok" ? 0 : s == "infeasible" ? 1 : s == "failed" ? 2 : 3;
}

// One validation row as stored.
struct VRow {
  std::string scenario, kind, status, error;
  std::optional<double> performance_m, takeoff_time_s, feasible, source_m;
  json details;
};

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

}  // namespace

const std::vector<std::string>& ValidationTableNames() {
  static const std::vector<std::string> names = {"validation3", "validation4", "validation5",
                                                 "validation7", "validation8"};
  return names;
}

std::string RenderValidationReport(store::Store& store, const std::string& table,
                                   const std::string& format, double drift_threshold) {
  if (format != "md" && format != "csv") {
    throw std::invalid_argument("validation tables are md or csv, not '" + format + "'");
  }
  const TableDef def = Define(table);
  std::vector<RunRow> runs;
  for (const auto& row : store.Select(
                              "SELECT r.key, r.status, r.spec_json, r.finished_at, s.performance_m "
                              "FROM runs AS r LEFT JOIN results AS s ON s.run_key = r.key")
                             .rows) {
    RunRow r;
    r.key = AsText(row[0]);
    r.status = AsText(row[1]);
    r.spec = json::parse(AsText(row[2]), nullptr, false);
    if (!r.spec.is_object()) continue;
    r.finished_at = AsDouble(row[3]).value_or(0);
    r.value_m = AsDouble(row[4]);
    runs.push_back(std::move(r));
  }

  const bool md = format == "md";
  std::ostringstream o;
  const std::vector<std::string> header = {
      "cell", "run", "stored m", "h", "h/2", "h/4", "order p", "robust worst", "robust feasible",
      "MuJoCo", "MuJoCo take-off s", "MuJoCo torque RMS N m", "flags"};
  if (md) {
    o << "## " << def.title << "\n\n";
    for (const auto& h : header) o << "| " << h << " ";
    o << "|\n";
    for (size_t i = 0; i < header.size(); ++i) o << "|---";
    o << "|\n";
  } else {
    for (size_t i = 0; i < header.size(); ++i) o << (i ? "," : "") << header[i];
    o << "\n";
  }
  int flagged = 0, validated = 0;
  for (const Cell& cell : def.cells) {
    const RunRow* run = nullptr;
    for (const RunRow& r : runs) {
      if (!Matches(r, cell)) continue;
      if (!run || StatusRank(r.status) < StatusRank(run->status) ||
          (StatusRank(r.status) == StatusRank(run->status) && r.finished_at > run->finished_at)) {
        run = &r;
      }
    }
    std::vector<std::string> col(header.size(), "—");
    col[0] = cell.label;
    std::vector<std::string> flags;
    if (!run) {
      flags.push_back("missing");
    } else {
      col[1] = run->key.substr(0, 12) + " (" + run->status + ")";
      col[2] = Num(run->value_m);
      std::map<std::string, VRow> v;
      std::vector<const VRow*> robust;
      for (const auto& row :
           store.Select("SELECT scenario, kind, status, error, performance_m, takeoff_time_s, "
                        "feasible, source_performance_m, details_json FROM validation "
                        "WHERE run_key = ? ORDER BY rowid",
                        {store::Value(run->key)})
               .rows) {
        VRow r{AsText(row[0]), AsText(row[1]), AsText(row[2]), AsText(row[3]), AsDouble(row[4]),
               AsDouble(row[5]), AsDouble(row[6]), AsDouble(row[7]),
               json::parse(AsText(row[8]), nullptr, false)};
        v[r.scenario] = r;
      }
      for (const auto& [name, r] : v) {
        if (r.kind == "robust") robust.push_back(&r);
      }
      if (v.empty()) {
        flags.push_back("not validated");
      } else {
        ++validated;
        const VRow* nominal = v.count("nominal") ? &v["nominal"] : nullptr;
        if (nominal && run->value_m && nominal->source_m &&
            std::fabs(*nominal->source_m - *run->value_m) > 1e-9) {
          flags.push_back("stale (value changed since validation)");
        }
        const auto step = [&](const char* name) -> std::string {
          if (!v.count(name)) return "—";
          const VRow& r = v[name];
          if (r.status != "ok") return "failed";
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
            if (r->status != "ok" || !r->feasible || *r->feasible == 0) ++infeasible;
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
              if (r->status != "ok" || !r->feasible || *r->feasible == 0) names += (names.empty() ? "" : " ") + r->scenario;
            }
            col[8] += " (infeasible: " + names + ")";
          }
          col[8] += "; torque up to " + Num(ratio, 3) + "x";
        }
        if (v.count("mujoco")) {
          const VRow& m = v["mujoco"];
          if (m.status != "ok") {
            col[9] = "failed";
            flags.push_back("MuJoCo failed: " + m.error);
          } else if (m.performance_m && nominal && nominal->performance_m) {
            col[9] = Num(m.performance_m) + " (" + Rel(*m.performance_m, *nominal->performance_m) + ")";
            const json& d = m.details;
            const auto js_to = d.value("jumpsweep_takeoff_time_s", json());
            col[10] = Num(m.takeoff_time_s, 4) + " vs " + (js_to.is_number() ? Num(js_to.get<double>(), 4) : "—");
            if (d.contains("torque_rms_diff_Nm")) {
              const auto& t = d["torque_rms_diff_Nm"];
              col[11] = Num(t[0].get<double>(), 2) + ", " + Num(t[1].get<double>(), 2) + ", " + Num(t[2].get<double>(), 2);
            }
            if (d.contains("torque_rms_diff_h4_Nm") && d["torque_rms_diff_h4_Nm"].is_array()) {
              const auto& t = d["torque_rms_diff_h4_Nm"];
              col[11] += " (h/4: " + Num(t[0].get<double>(), 2) + ", " + Num(t[1].get<double>(), 2) + ", " + Num(t[2].get<double>(), 2) + ")";
            }
            if (std::fabs(*m.performance_m / *nominal->performance_m - 1) > drift_threshold) {
              flags.push_back("MuJoCo " + Rel(*m.performance_m, *nominal->performance_m));
            }
          }
        }
      }
    }
    if (!flags.empty()) ++flagged;
    std::string f;
    for (const auto& s : flags) f += (f.empty() ? "" : "; ") + s;
    col[12] = f.empty() ? "" : f;
    for (size_t i = 0; i < col.size(); ++i) {
      if (md) {
        o << "| " << col[i] << " ";
      } else {
        std::string s = col[i];
        if (s.find_first_of(",\"") != std::string::npos) {
          std::string q = "\"";
          for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
          s = q + "\"";
        }
        o << (i ? "," : "") << s;
      }
    }
    o << (md ? "|\n" : "\n");
  }
  if (md) {
    char thr[32];
    std::snprintf(thr, sizeof thr, "%.3g%%", 100 * drift_threshold);
    o << "\n" << validated << " of " << def.cells.size() << " cells validated; " << flagged
      << " flagged (relative change above " << thr
      << " at h/4 or in MuJoCo, or missing, stale, failed). Values are the task performance in m "
         "(jump height, or distance for the broad jump); percentages are relative to the "
         "re-simulation at the run's own h. Order p = log2((J(h) - J(h/2)) / (J(h/2) - J(h/4))), "
         "1 for first-order time stepping. Robust worst: the lowest performance over friction "
         "0.4/0.8, each link mass +-5 %, stiffness +-10 % and activation angle +-2 deg (springs "
         "only); robust feasible: scenarios feasible by MODEL.md section 7. MuJoCo: the motion "
         "replayed with stiff joint servos on MuJoCo's soft contact (README, Validation); its "
         "torque RMS is the RMS difference to jumpsweep's torques (hip, knee, ankle).\n";
  }
  return o.str();
}

}  // namespace jumpsweep::report
