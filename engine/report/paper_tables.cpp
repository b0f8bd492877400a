#include "engine/report/paper_tables.h"

#include <algorithm>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>

#include "engine/model/robot_model.h"

namespace jumpsweep::report {
namespace {

// ---- cell text ----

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

// ---- the tables ----

struct RobotCase {
  std::string name, label;
  double stiffness, angle_deg;
};

// Height (or distance) and time rows for a few robots; the ratio
// biarticular / conventional in the notes (Tables III and VIII).
Grid RobotsTable(Lookup& lk, const PaperValues& paper, const std::string& table,
                 const std::string& title, const std::string& task, Metric metric,
                 const std::string& value_row, const std::string& value_key,
                 const std::vector<RobotCase>& robots, const std::string& engine_version) {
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
    g.cells[0].push_back({EngineText(o), PaperText(paper.At({table, value_key, rc.name}))});
    const auto paper_min = paper.At({table, "optimization_time_min", rc.name});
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
                      PaperRatio(paper.At({table, value_key, rc.name}),
                                 paper.At({table, value_key, "conventional"})));
  }
  return g;
}

Grid Table3(Lookup& lk, const PaperValues& paper, const std::string& v) {
  return RobotsTable(lk, paper, "table3", "Table III: Optimization of vertical jump", "vertical",
                     Metric::kHeight, "Maximum jump height (m)", "jump_height_m",
                     {{"conventional", "Conventional", kAny, kAny},
                      {"monoarticular", "Mono-articulated (k=10000, θ0=-90°)", 10000, -90},
                      {"biarticular", "Bi-articulated (k=10000, θ0=-90°)", 10000, -90}},
                     v);
}

Grid Table8(Lookup& lk, const PaperValues& paper, const std::string& v) {
  return RobotsTable(lk, paper, "table8", "Table VIII: Maximum distance broad jump (t_f = 0.8 s)",
                     "broad", Metric::kDistance, "Maximum distance (m)", "jump_distance_m",
                     {{"conventional", "Conventional robot", kAny, kAny},
                      {"biarticular", "Biarticulated robot (k=5000, θ0=-80°)", 5000, -80}},
                     v);
}

// A biarticular height grid: rows x columns of (stiffness, angle), plus a
// row with the best row value per column (engine and paper).
Grid HeightGrid(Lookup& lk, const PaperValues& paper, const std::string& table,
                const std::string& title, const std::string& corner,
                const std::vector<double>& rows, bool rows_are_angles,
                const std::vector<double>& cols, const std::string& best_label,
                const std::string& engine_version) {
  Grid g;
  g.title = title;
  g.corner = corner;
  for (double c : cols) {
    g.columns.push_back(rows_are_angles ? "k=" + Short(c) : "θ0=" + Short(c) + "°");
  }
  std::vector<std::vector<Outcome>> got(rows.size());
  std::vector<std::vector<std::optional<double>>> paper_value(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) {
    g.row_labels.push_back(Short(rows[r]));
    g.cells.emplace_back();
    for (double c : cols) {
      const double k = rows_are_angles ? c : rows[r];
      const double angle = rows_are_angles ? rows[r] : c;
      got[r].push_back(lk.Get({"vertical", "biarticular", "paper", k, angle}, Metric::kHeight));
      paper_value[r].push_back(paper.At({table, Short(rows[r]), Short(c)}));
      g.cells[r].push_back({EngineText(got[r].back()), PaperText(paper_value[r].back())});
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
      if (paper_value[r][c] && (pb < 0 || *paper_value[r][c] > *paper_value[pb][c])) {
        pb = static_cast<int>(r);
      }
    }
    Cell cell;
    cell.engine = eb < 0 ? "n/a (no ok cell)"
                         : Short(rows[eb]) + " at " + Fixed(got[eb][c].value, 4) +
                               (ok < static_cast<int>(rows.size())
                                    ? ", of " + std::to_string(ok) + "/" + std::to_string(rows.size())
                                    : "");
    cell.paper = pb < 0 ? "n/a" : Short(rows[pb]) + " at " + Fixed(*paper_value[pb][c], 4);
    g.cells.back().push_back(cell);
  }
  g.notes = lk.SettingsNotes(engine_version);
  return g;
}

Grid Table4(Lookup& lk, const PaperValues& paper, const std::string& v) {
  return HeightGrid(lk, paper, "table4",
                    "Table IV: Activation moment angle optimization for selected stiffness "
                    "(jump height, m)",
                    "Activation angle (°)", {-70, -80, -90, -100, -110}, true, {5000, 10000, 15000},
                    "Best θ0 (°) per k", v);
}

Grid Table5(Lookup& lk, const PaperValues& paper, const std::string& v) {
  return HeightGrid(lk, paper, "table5",
                    "Table V: Stiffness optimization for selected activation angles (jump height, m)",
                    "Stiffness (N/m)", {5000, 7000, 9000, 11000, 13000}, false, {-80, -90, -100},
                    "Best k (N/m) per θ0", v);
}

const std::vector<std::string> kMassSets = {"I", "II", "III", "IV", "V"};

Grid Table6(const PaperValues& paper, const std::string& v) {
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
      const auto p = paper.At({"table6", kMassSets[s], links[l].second});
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

Grid Table7(Lookup& lk, const PaperValues& paper, const std::string& v) {
  Grid g;
  g.title = "Table VII: Maximum height jumps for selected link masses (jump height, m)";
  g.corner = "Link masses set";
  g.columns = {"Conventional robot", "Biarticulated robot (k=10000, θ0=-90°)",
               "Ratio biarticular/conventional"};
  for (const auto& set : kMassSets) {
    const Outcome conv = lk.Get({"vertical", "conventional", set, kAny, kAny}, Metric::kHeight);
    const Outcome bi = lk.Get({"vertical", "biarticular", set, 10000, -90}, Metric::kHeight);
    const auto pc = paper.At({"table7", set, "conventional"});
    const auto pb = paper.At({"table7", set, "biarticular"});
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

bool TableUsesRuns(const std::string& table) { return table != "table6"; }

Grid BuildPaperTable(const std::string& table, Lookup& lk, const PaperValues& paper,
                     const std::string& engine_version) {
  if (table == "table3") return Table3(lk, paper, engine_version);
  if (table == "table4") return Table4(lk, paper, engine_version);
  if (table == "table5") return Table5(lk, paper, engine_version);
  if (table == "table6") return Table6(paper, engine_version);
  if (table == "table7") return Table7(lk, paper, engine_version);
  if (table == "table8") return Table8(lk, paper, engine_version);
  throw std::invalid_argument("unknown report table '" + table + "' (table3 ... table8)");
}

}  // namespace jumpsweep::report
