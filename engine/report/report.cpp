#include "engine/report/report.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/model/robot_model.h"

namespace jumpsweep::report {
namespace {

using nlohmann::json;

constexpr double kAny = std::numeric_limits<double>::quiet_NaN();

// ---- runs in the database ----

struct RunRow {
  std::string key, status, engine_version;
  json spec;
  std::optional<double> wall_time_s, height_m, distance_m;
  double finished_at = 0;
  // The winner's flights, lowest body point and spring.
  std::optional<double> jumps, unweightings, min_clearance_m, peak_tension_N;
  std::string min_clearance_point, best_origin;
};

std::optional<double> AsDouble(const store::Value& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<int64_t>(&v)) return static_cast<double>(*i);
  return std::nullopt;
}

std::string AsText(const store::Value& v) {
  return std::holds_alternative<std::nullptr_t>(v) ? "" : store::ValueToString(v);
}

std::vector<RunRow> LoadRuns(store::Store& store) {
  const store::Table t = store.Select(
      "SELECT r.key, r.status, r.spec_json, r.engine_version, r.wall_time_s, r.finished_at, "
      "s.jump_height_m, s.jump_distance_m, s.jumps, s.unweightings, s.min_clearance_m, "
      "s.min_clearance_point, s.peak_spring_tension_N, s.best_origin "
      "FROM runs AS r LEFT JOIN results AS s ON s.run_key = r.key ORDER BY r.key");
  std::vector<RunRow> runs;
  for (const auto& row : t.rows) {
    RunRow r;
    r.key = AsText(row[0]);
    r.status = AsText(row[1]);
    r.spec = json::parse(AsText(row[2]), nullptr, /*allow_exceptions=*/false);
    if (!r.spec.is_object()) continue;
    r.engine_version = AsText(row[3]);
    r.wall_time_s = AsDouble(row[4]);
    r.finished_at = AsDouble(row[5]).value_or(0);
    r.height_m = AsDouble(row[6]);
    r.distance_m = AsDouble(row[7]);
    r.jumps = AsDouble(row[8]);
    r.unweightings = AsDouble(row[9]);
    r.min_clearance_m = AsDouble(row[10]);
    r.min_clearance_point = AsText(row[11]);
    r.peak_tension_N = AsDouble(row[12]);
    r.best_origin = AsText(row[13]);
    runs.push_back(std::move(r));
  }
  return runs;
}

// The spec values that identify one cell of a paper table.
struct Want {
  std::string task, robot, masses;
  double stiffness = kAny, angle_deg = kAny;  // kAny: not compared (conventional)
};

bool NumberMatches(const json& spec, const char* key, double want) {
  if (std::isnan(want)) return true;
  const auto it = spec.find(key);
  return it != spec.end() && it->is_number() && std::fabs(it->get<double>() - want) < 1e-9;
}

bool TextMatches(const json& spec, const char* key, const std::string& want) {
  const auto it = spec.find(key);
  return it != spec.end() && it->is_string() && it->get<std::string>() == want;
}

int StatusRank(const std::string& status) {
  if (status == "ok") return 0;
  if (status == "infeasible") return 1;
  if (status == "failed") return 2;
  return 3;  // running, pending
}

// The run for a cell: the best status among matching runs, then the latest.
const RunRow* FindRun(const std::vector<RunRow>& runs, const Want& w) {
  const RunRow* best = nullptr;
  for (const RunRow& r : runs) {
    if (!TextMatches(r.spec, "task", w.task) || !TextMatches(r.spec, "robot", w.robot) ||
        !TextMatches(r.spec, "masses", w.masses) ||
        !NumberMatches(r.spec, "spring.stiffness", w.stiffness) ||
        !NumberMatches(r.spec, "spring.activation_angle_deg", w.angle_deg)) {
      continue;
    }
    if (!best || StatusRank(r.status) < StatusRank(best->status) ||
        (StatusRank(r.status) == StatusRank(best->status) && r.finished_at > best->finished_at)) {
      best = &r;
    }
  }
  return best;
}

// ---- cell values ----

// What a cell's number means (the README's "A run's value").
const char* const kValueDefinition =
    "Value: each cell is the best task performance among the motions its search found that are "
    "feasible: |tau| <= 1.01 x 20 N m and |qdot| <= 1.01 x 20 rad/s at every step, trunk within "
    "10 deg of upright at t_f, penetration <= 2 mm, exactly one jump (a flight of >= 20 ms "
    "entered with upward COM velocity; lift-offs entered moving down are unweighting), and every "
    "body point other than heel and toe at or above the ground. Penalty and regularizing terms "
    "steer the search only; they never rank two feasible motions. A sweep's cells are "
    "cross-seeded: every cell also tried every other cell's winner (the motion does not depend "
    "on the spring).";

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string Short(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// The engine's outcome for one cell: a number only when the run is ok.
struct Outcome {
  std::string mark;  // "" (value valid), missing, failed, infeasible
  double value = 0;
  double wall_time_s = 0;
  bool ok() const { return mark.empty(); }
};

enum class Metric { kHeight, kDistance };

// Collects the runs a table used, for its settings and version lines.
class Lookup {
 public:
  Lookup(const std::vector<RunRow>& runs, const json& paper) : runs_(runs), paper_(paper) {}

  Outcome Get(const Want& w, Metric metric) {
    const RunRow* r = FindRun(runs_, w);
    Outcome o;
    if (r) used_.insert(r);
    if (!r || StatusRank(r->status) == 3) {
      o.mark = "missing";
    } else if (r->status != "ok") {
      o.mark = r->status;
    } else {
      const auto& v = metric == Metric::kHeight ? r->height_m : r->distance_m;
      if (!v) {
        o.mark = "missing";
      } else {
        o.value = *v;
        o.wall_time_s = r->wall_time_s.value_or(0);
      }
    }
    counts_[o.ok() ? "ok" : o.mark]++;
    return o;
  }

  // The paper's number at path (e.g. {"table4", "-70", "5000"}).
  std::optional<double> Paper(const std::vector<std::string>& path) const {
    const json* j = &paper_;
    for (const auto& p : path) {
      if (!j->is_object() || !j->contains(p)) return std::nullopt;
      j = &(*j)[p];
    }
    if (!j->is_number()) return std::nullopt;
    return j->get<double>();
  }

  // "Settings: ..." and "Engine: ..." lines for the runs used so far.
  std::vector<std::string> SettingsNotes(const std::string& engine_version) const {
    std::set<std::string> settings, versions;
    for (const RunRow* r : used_) {
      settings.insert("search.evaluations " + Get(r->spec, "search.evaluations") +
                      ", search.polish " + Get(r->spec, "search.polish") + ", starts " +
                      Get(r->spec, "starts") + ", solver.max_iterations " +
                      Get(r->spec, "solver.max_iterations") + ", solver.function_tolerance " +
                      Get(r->spec, "solver.function_tolerance"));
      if (!r->engine_version.empty()) versions.insert(r->engine_version);
    }
    std::vector<std::string> notes;
    notes.push_back(kValueDefinition);
    notes.push_back("Settings: " + (settings.empty() ? std::string("no runs found") : Join(settings)));
    notes.push_back("Engine version of the runs: " +
                    (versions.empty() ? std::string("none finished") : Join(versions)) +
                    "; report by " + engine_version);
    // The physical-jump rules over the ok cells used.
    int ok = 0, one_jump = 0, unweighting = 0, cross = 0;
    double lowest = INFINITY, tension = 0;
    std::string lowest_point;
    for (const RunRow* r : used_) {
      if (r->status != "ok") continue;
      ++ok;
      one_jump += r->jumps.value_or(-1) == 1;
      unweighting += r->unweightings.value_or(0) > 0;
      cross += r->best_origin == "cross-seed";
      tension = std::max(tension, r->peak_tension_N.value_or(0));
      if (r->min_clearance_m && *r->min_clearance_m < lowest) {
        lowest = *r->min_clearance_m;
        lowest_point = r->min_clearance_point;
      }
    }
    if (ok > 0) {
      notes.push_back("Physical jump: " + std::to_string(one_jump) + " of " + std::to_string(ok) +
                      " ok cells jump exactly once (" + std::to_string(unweighting) +
                      " after an unweighting lift-off); lowest body point over the cells " +
                      Fixed(lowest * 1000, 1) + " mm (" + lowest_point + ")");
      notes.push_back("Winners: " + std::to_string(cross) + " of " + std::to_string(ok) +
                      " cells hold a motion found by cross-seeding (another cell's winner, "
                      "replayed and polished); largest peak spring tension " + Fixed(tension, 1) +
                      " N");
    }
    std::string cells = "Cells:";
    for (const char* s : {"ok", "infeasible", "failed", "missing"}) {
      const auto it = counts_.find(s);
      cells += std::string(" ") + s + " " + std::to_string(it == counts_.end() ? 0 : it->second);
    }
    notes.push_back(cells);
    return notes;
  }

 private:
  static std::string Get(const json& spec, const char* key) {
    const auto it = spec.find(key);
    if (it == spec.end()) return "?";
    return it->is_number_float() ? Short(it->get<double>()) : it->dump();
  }
  static std::string Join(const std::set<std::string>& s) {
    std::string out;
    for (const auto& x : s) out += (out.empty() ? "" : " | ") + x;
    return out;
  }

  const std::vector<RunRow>& runs_;
  const json& paper_;
  std::set<const RunRow*> used_;
  std::map<std::string, int> counts_;
};

// ---- the table model, rendered by format ----

struct Cell {
  std::string engine, paper;  // display text; engine is a mark when not ok
};

struct Grid {
  std::string title, corner;
  std::vector<std::string> columns, row_labels;
  std::vector<std::vector<Cell>> cells;
  std::vector<std::string> notes;
};

std::string EngineText(const Outcome& o, int digits = 4) {
  return o.ok() ? Fixed(o.value, digits) : o.mark;
}

std::string PaperText(const std::optional<double>& v, int digits = 4) {
  return v ? Fixed(*v, digits) : "n/a";
}

// a / b as text, or why not.
std::string Ratio(const Outcome& a, const Outcome& b, const std::string& a_name,
                  const std::string& b_name) {
  if (!a.ok()) return "n/a (" + a_name + " " + a.mark + ")";
  if (!b.ok()) return "n/a (" + b_name + " " + b.mark + ")";
  if (b.value == 0) return "n/a (" + b_name + " is 0)";
  return Fixed(a.value / b.value, 4);
}

std::string PaperRatio(const std::optional<double>& a, const std::optional<double>& b) {
  return a && b && *b != 0 ? Fixed(*a / *b, 4) : "n/a";
}

std::string MdCell(const Cell& c) { return c.engine + " (paper " + c.paper + ")"; }

std::string RenderMd(const Grid& g) {
  std::ostringstream out;
  out << "### " << g.title << "\n\n";
  out << "| " << g.corner << " |";
  for (const auto& c : g.columns) out << " " << c << " |";
  out << "\n|---|";
  for (size_t i = 0; i < g.columns.size(); ++i) out << "---|";
  out << "\n";
  for (size_t r = 0; r < g.row_labels.size(); ++r) {
    out << "| " << g.row_labels[r] << " |";
    for (const Cell& c : g.cells[r]) out << " " << MdCell(c) << " |";
    out << "\n";
  }
  out << "\n";
  for (const auto& n : g.notes) out << "- " << n << "\n";
  return out.str();
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// Header comment lines start with "# "; then one row per paper row with an
// engine and a paper column per paper column.
std::string RenderCsv(const Grid& g) {
  std::ostringstream out;
  out << "# " << g.title << "\n";
  for (const auto& n : g.notes) out << "# " << n << "\n";
  out << CsvField(g.corner);
  for (const auto& c : g.columns) out << "," << CsvField(c + " engine") << "," << CsvField(c + " paper");
  out << "\n";
  for (size_t r = 0; r < g.row_labels.size(); ++r) {
    out << CsvField(g.row_labels[r]);
    for (const Cell& c : g.cells[r]) out << "," << CsvField(c.engine) << "," << CsvField(c.paper);
    out << "\n";
  }
  return out.str();
}

std::string TexEscape(const std::string& s) {
  const std::string theta0 = "θ0", degree = "°";  // multi-byte in UTF-8
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, theta0.size(), theta0) == 0) {
      out += "$\\theta_0$";
      i += theta0.size() - 1;
    } else if (s.compare(i, degree.size(), degree) == 0) {
      out += "$^\\circ$";
      i += degree.size() - 1;
    } else if (std::string("&%$#_{}").find(s[i]) != std::string::npos) {
      out += std::string("\\") + s[i];
    } else {
      out += s[i];
    }
  }
  return out;
}

std::string RenderTex(const Grid& g) {
  std::ostringstream out;
  out << "% " << g.title << "\n";
  out << "\\begin{tabular}{l|" << std::string(g.columns.size(), 'c') << "}\n\\hline\n";
  out << TexEscape(g.corner);
  for (const auto& c : g.columns) out << " & " << TexEscape(c);
  out << " \\\\\n\\hline\n";
  for (size_t r = 0; r < g.row_labels.size(); ++r) {
    out << TexEscape(g.row_labels[r]);
    for (const Cell& c : g.cells[r]) out << " & " << TexEscape(MdCell(c));
    out << " \\\\\n";
  }
  out << "\\hline\n\\end{tabular}\n";
  for (const auto& n : g.notes) out << "\\par\\noindent " << TexEscape(n) << "\n";
  return out.str();
}

// ---- the paper's tables ----

struct RobotCase {
  std::string name, label;
  double stiffness, angle_deg;
};

// Height (or distance) and time rows for a few robots; the ratio
// biarticular / conventional in the notes (Tables III and VIII).
Grid RobotsTable(Lookup& lk, const std::string& table, const std::string& title,
                 const std::string& task, Metric metric, const std::string& value_row,
                 const std::string& value_key, const std::vector<RobotCase>& robots,
                 const std::string& engine_version) {
  Grid g;
  g.title = title;
  g.corner = "";
  g.row_labels = {value_row, "Optimization time (engine s, paper min)"};
  g.cells.resize(2);
  std::map<std::string, Outcome> got;
  for (const RobotCase& rc : robots) {
    g.columns.push_back(rc.label);
    const Outcome o = lk.Get({task, rc.name, "paper", rc.stiffness, rc.angle_deg}, metric);
    got[rc.name] = o;
    g.cells[0].push_back({EngineText(o), PaperText(lk.Paper({table, value_key, rc.name}))});
    const auto paper_min = lk.Paper({table, "optimization_time_min", rc.name});
    g.cells[1].push_back({o.ok() ? Fixed(o.wall_time_s, 1) + " s" : o.mark,
                          paper_min ? Short(*paper_min) + " min" : "n/a"});
  }
  g.notes = lk.SettingsNotes(engine_version);
  const std::string what = metric == Metric::kHeight ? "height" : "distance";
  for (const RobotCase& rc : robots) {
    if (rc.name == "conventional") continue;
    g.notes.push_back("Ratio " + rc.name + "/conventional (" + what + "): engine " +
                      Ratio(got[rc.name], got["conventional"], rc.name, "conventional") +
                      ", paper " +
                      PaperRatio(lk.Paper({table, value_key, rc.name}),
                                 lk.Paper({table, value_key, "conventional"})));
  }
  return g;
}

Grid Table3(Lookup& lk, const std::string& v) {
  return RobotsTable(lk, "table3", "Table III: Optimization of vertical jump", "vertical",
                     Metric::kHeight, "Maximum jump height (m)", "jump_height_m",
                     {{"conventional", "Conventional", kAny, kAny},
                      {"monoarticular", "Mono-articulated (k=10000, θ0=-90°)", 10000, -90},
                      {"biarticular", "Bi-articulated (k=10000, θ0=-90°)", 10000, -90}},
                     v);
}

Grid Table8(Lookup& lk, const std::string& v) {
  return RobotsTable(lk, "table8", "Table VIII: Maximum distance broad jump (t_f = 0.8 s)", "broad",
                     Metric::kDistance, "Maximum distance (m)", "jump_distance_m",
                     {{"conventional", "Conventional robot", kAny, kAny},
                      {"biarticular", "Biarticulated robot (k=5000, θ0=-80°)", 5000, -80}},
                     v);
}

// A biarticular height grid: rows x columns of (stiffness, angle), plus a
// row with the best row value per column (engine and paper).
Grid HeightGrid(Lookup& lk, const std::string& table, const std::string& title,
                const std::string& corner, const std::vector<double>& rows, bool rows_are_angles,
                const std::vector<double>& cols, const std::string& best_label,
                const std::string& engine_version) {
  Grid g;
  g.title = title;
  g.corner = corner;
  for (double c : cols) {
    g.columns.push_back(rows_are_angles ? "k=" + Short(c) : "θ0=" + Short(c) + "°");
  }
  std::vector<std::vector<Outcome>> got(rows.size());
  std::vector<std::vector<std::optional<double>>> paper(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) {
    g.row_labels.push_back(Short(rows[r]));
    g.cells.emplace_back();
    for (double c : cols) {
      const double k = rows_are_angles ? c : rows[r];
      const double angle = rows_are_angles ? rows[r] : c;
      got[r].push_back(lk.Get({"vertical", "biarticular", "paper", k, angle}, Metric::kHeight));
      paper[r].push_back(lk.Paper({table, Short(rows[r]), Short(c)}));
      g.cells[r].push_back({EngineText(got[r].back()), PaperText(paper[r].back())});
    }
  }
  g.row_labels.push_back(best_label);
  g.cells.emplace_back();
  for (size_t c = 0; c < cols.size(); ++c) {
    int eb = -1, pb = -1, ok = 0;
    for (size_t r = 0; r < rows.size(); ++r) {
      if (got[r][c].ok()) {
        ++ok;
        if (eb < 0 || got[r][c].value > got[eb][c].value) eb = static_cast<int>(r);
      }
      if (paper[r][c] && (pb < 0 || *paper[r][c] > *paper[pb][c])) pb = static_cast<int>(r);
    }
    Cell cell;
    cell.engine = eb < 0 ? "n/a (no ok cell)"
                         : Short(rows[eb]) + " at " + Fixed(got[eb][c].value, 4) +
                               (ok < static_cast<int>(rows.size())
                                    ? ", of " + std::to_string(ok) + "/" + std::to_string(rows.size())
                                    : "");
    cell.paper = pb < 0 ? "n/a" : Short(rows[pb]) + " at " + Fixed(*paper[pb][c], 4);
    g.cells.back().push_back(cell);
  }
  g.notes = lk.SettingsNotes(engine_version);
  return g;
}

Grid Table4(Lookup& lk, const std::string& v) {
  return HeightGrid(lk, "table4",
                    "Table IV: Activation moment angle optimization for selected stiffness "
                    "(jump height, m)",
                    "Activation angle (°)", {-70, -80, -90, -100, -110}, true, {5000, 10000, 15000},
                    "Best θ0 (°) per k", v);
}

Grid Table5(Lookup& lk, const std::string& v) {
  return HeightGrid(lk, "table5",
                    "Table V: Stiffness optimization for selected activation angles (jump height, m)",
                    "Stiffness (N/m)", {5000, 7000, 9000, 11000, 13000}, false, {-80, -90, -100},
                    "Best k (N/m) per θ0", v);
}

const std::vector<std::string> kMassSets = {"I", "II", "III", "IV", "V"};

Grid Table6(Lookup& lk, const std::string& v) {
  Grid g;
  g.title = "Table VI: Selected link masses set (kg)";
  g.corner = "Link";
  g.columns = kMassSets;
  const std::vector<std::pair<std::string, std::string>> links = {
      {"Trunk", "trunk"}, {"Thigh", "thigh"}, {"Calf", "calf"}, {"Foot", "foot"}};
  std::vector<MassSet> sets;
  for (const auto& s : kMassSets) sets.push_back(MassSetByName(s));
  std::vector<double> engine_total(sets.size(), 0), paper_total(sets.size(), 0);
  for (size_t l = 0; l < links.size(); ++l) {
    g.row_labels.push_back(links[l].first);
    g.cells.emplace_back();
    for (size_t s = 0; s < sets.size(); ++s) {
      const MassSet& m = sets[s];
      const double e = l == 0 ? m.trunk_kg : l == 1 ? m.thigh_kg : l == 2 ? m.calf_kg : m.foot_kg;
      const auto p = lk.Paper({"table6", kMassSets[s], links[l].second});
      engine_total[s] += e;
      paper_total[s] += p.value_or(0);
      g.cells.back().push_back({Short(e), p ? Short(*p) : "n/a"});
    }
  }
  g.row_labels.push_back("Total");
  g.cells.emplace_back();
  for (size_t s = 0; s < sets.size(); ++s) {
    g.cells.back().push_back({Short(engine_total[s]), Short(paper_total[s])});
  }
  g.notes = {"Engine: the mass sets the engine uses (masses = \"I\" ... \"V\"); no runs involved",
             "Report by " + v};
  return g;
}

Grid Table7(Lookup& lk, const std::string& v) {
  Grid g;
  g.title = "Table VII: Maximum height jumps for selected link masses (jump height, m)";
  g.corner = "Link masses set";
  g.columns = {"Conventional robot", "Biarticulated robot (k=10000, θ0=-90°)",
               "Ratio biarticular/conventional"};
  for (const auto& set : kMassSets) {
    const Outcome conv = lk.Get({"vertical", "conventional", set, kAny, kAny}, Metric::kHeight);
    const Outcome bi = lk.Get({"vertical", "biarticular", set, 10000, -90}, Metric::kHeight);
    const auto pc = lk.Paper({"table7", set, "conventional"});
    const auto pb = lk.Paper({"table7", set, "biarticular"});
    g.row_labels.push_back(set);
    g.cells.push_back({{EngineText(conv), PaperText(pc)},
                       {EngineText(bi), PaperText(pb)},
                       {Ratio(bi, conv, "biarticular", "conventional"), PaperRatio(pb, pc)}});
  }
  g.notes = lk.SettingsNotes(v);
  return g;
}

}  // namespace

const std::vector<std::string>& TableNames() {
  static const std::vector<std::string> names = {"table3", "table4", "table5",
                                                 "table6", "table7", "table8"};
  return names;
}

const std::vector<std::string>& FormatNames() {
  static const std::vector<std::string> names = {"md", "csv", "tex"};
  return names;
}

std::string RenderReport(store::Store& store, const std::string& table, const std::string& format,
                         const nlohmann::json& paper_values, const std::string& engine_version) {
  if (format != "md" && format != "csv" && format != "tex") {
    throw std::invalid_argument("unknown report format '" + format + "' (md, csv or tex)");
  }
  Grid (*build)(Lookup&, const std::string&) = nullptr;
  if (table == "table3") build = Table3;
  else if (table == "table4") build = Table4;
  else if (table == "table5") build = Table5;
  else if (table == "table6") build = Table6;
  else if (table == "table7") build = Table7;
  else if (table == "table8") build = Table8;
  else throw std::invalid_argument("unknown report table '" + table + "' (table3 ... table8)");
  const std::vector<RunRow> runs = table == "table6" ? std::vector<RunRow>{} : LoadRuns(store);
  Lookup lk(runs, paper_values);
  const Grid g = build(lk, engine_version);
  if (format == "csv") return RenderCsv(g);
  if (format == "tex") return RenderTex(g);
  return RenderMd(g);
}

std::string RenderAll(store::Store& store, const std::string& format,
                      const nlohmann::json& paper_values, const std::string& engine_version) {
  std::string out;
  for (const auto& t : TableNames()) {
    if (!out.empty()) out += "\n";
    out += RenderReport(store, t, format, paper_values, engine_version);
  }
  return out;
}

}  // namespace jumpsweep::report
