#include "engine/report/paper_tables.h"

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>

#include "engine/model/robot_model.h"
#include "engine/report/embedded.h"
#include "engine/spec/spec_error.h"

namespace jumpsweep::report {
namespace {

// ---- derived entries ----

// a / b, or why not.
Entry Ratio(const Outcome& a, const Outcome& b, const std::string& a_name,
            const std::string& b_name) {
  using Why = Entry::Why;
  if (!a.ok()) return Entry::NotAvailable(Why::kOperand, a_name, a.value.kind);
  if (!b.ok()) return Entry::NotAvailable(Why::kOperand, b_name, b.value.kind);
  if (b.value.number == 0) return Entry::NotAvailable(Why::kZeroBelow, b_name);
  return Entry::Number(a.value.number / b.value.number, Unit::kRatio);
}

Entry PaperRatio(const std::optional<double>& a, const std::optional<double>& b) {
  return a && b && *b != 0 ? Entry::Number(*a / *b, Unit::kRatio) : Entry::NotAvailable();
}

// ---- the sweep's cells ----

std::vector<CellSpec> CellsOf(const Sweep& sweep) {
  std::vector<CellSpec> cells;
  for (const SweepRun& r : sweep.runs) cells.push_back(CellSpecOf(r.canonical));
  return cells;
}

// The paper's robot names: Table III's column heads, and Tables VII's and VIII's.
const std::map<std::string, std::string> kTable3Robots = {{"conventional", "Conventional"},
                                                          {"monoarticular", "Mono-articulated"},
                                                          {"biarticular", "Bi-articulated"}};
const std::map<std::string, std::string> kRobotNames = {{"conventional", "Conventional robot"},
                                                        {"monoarticular", "Monoarticulated robot"},
                                                        {"biarticular", "Biarticulated robot"}};

// "Bi-articulated (k=10000, θ0=-90°)": the robot, with its spring's k (N/m)
// and θ0 (deg) unless it is conventional.
std::string RobotLabel(const std::map<std::string, std::string>& names, const CellSpec& c) {
  std::string label = names.at(c.robot);
  if (c.robot != "conventional") {
    label += " (k=" + Short(c.stiffness) + ", θ0=" + Short(c.angle_deg) + "°)";
  }
  return label;
}

using Label = std::function<std::string(const CellSpec&)>;

// A sweep's cells as the product of a row and a column axis: the distinct
// row and column labels in the sweep's order, and the cell of each pair
// (the first run with it). Every pair must have a run.
struct CellGrid {
  std::vector<std::string> rows, cols;
  std::map<std::pair<std::string, std::string>, CellSpec> at;
};

CellGrid ToGrid(const Sweep& sweep, const Label& row_of, const Label& col_of) {
  CellGrid g;
  for (const CellSpec& c : CellsOf(sweep)) {
    const std::string row = row_of(c), col = col_of(c);
    if (std::find(g.rows.begin(), g.rows.end(), row) == g.rows.end()) g.rows.push_back(row);
    if (std::find(g.cols.begin(), g.cols.end(), col) == g.cols.end()) g.cols.push_back(col);
    g.at.emplace(std::make_pair(row, col), c);
  }
  for (const auto& row : g.rows) {
    for (const auto& col : g.cols) {
      if (!g.at.count({row, col})) {
        throw SpecError(sweep.path, "a paper table's sweep must run every row with every column; "
                                    "no run for (" + row + ", " + col + ")");
      }
    }
  }
  return g;
}

// The row and column keys of the grid tables.
const Label kAngle = [](const CellSpec& c) { return Short(c.angle_deg); };
const Label kStiffness = [](const CellSpec& c) { return Short(c.stiffness); };
const Label kMasses = [](const CellSpec& c) { return c.masses; };
const Label kRobot = [](const CellSpec& c) { return RobotLabel(kRobotNames, c); };

// A grid table's cells: Table IV activation angles (rows) by stiffnesses,
// Table V the other way round, Table VII mass sets by robots.
CellGrid GridOf(const std::string& table, const Sweep& sweep) {
  if (table == "table4") return ToGrid(sweep, kAngle, kStiffness);
  if (table == "table5") return ToGrid(sweep, kStiffness, kAngle);
  if (table == "table7") return ToGrid(sweep, kMasses, kRobot);
  throw std::invalid_argument("report table '" + table + "' is not a grid (table4, table5, table7)");
}

// ---- the tables ----

// Height (or distance) and time rows, one column per run of the sweep; the
// ratio of each spring robot to the conventional one in the notes (Tables
// III and VIII).
Grid RobotsTable(Lookup& lk, const PaperValues& paper, const Sweep& sweep,
                 const std::string& table, const std::string& title, Metric metric,
                 const std::string& value_row, const std::string& value_key,
                 const std::map<std::string, std::string>& robot_names,
                 const std::string& engine_version) {
  Grid g;
  g.title = title;
  g.corner = "";
  g.row_labels = {value_row, "Optimization time (engine s, paper min)"};
  g.cells.resize(2);
  const std::vector<CellSpec> robots = CellsOf(sweep);
  std::map<std::string, Outcome> got;
  for (const CellSpec& rc : robots) {
    g.columns.push_back(RobotLabel(robot_names, rc));
    const Outcome o = lk.Get(rc, metric);
    got[rc.robot] = o;
    g.cells[0].push_back({o.value, Entry::Paper(paper.At({table, value_key, rc.robot})), o.key});
    g.cells[1].push_back({o.ok() ? Entry::Number(o.wall_time_s, Unit::kSecond, 1) : o.value,
                          Entry::Paper(paper.At({table, "optimization_time_min", rc.robot}),
                                       Unit::kMinute, kShortest),
                          o.key});
  }
  g.notes = lk.SettingsNotes(engine_version);
  const std::string what = metric == Metric::kHeight ? "height" : "distance";
  for (const CellSpec& rc : robots) {
    if (rc.robot == "conventional") continue;
    g.notes.push_back(
        "Ratio " + rc.robot + "/conventional (" + what + "): engine " +
        EntryText(Ratio(got[rc.robot], got["conventional"], rc.robot, "conventional")) +
        ", paper " +
        EntryText(PaperRatio(paper.At({table, value_key, rc.robot}),
                             paper.At({table, value_key, "conventional"}))));
  }
  return g;
}

Grid Table3(Lookup& lk, const PaperValues& paper, const Sweep& sweep, const std::string& v) {
  return RobotsTable(lk, paper, sweep, "table3", "Table III: Optimization of vertical jump",
                     Metric::kHeight, "Maximum jump height (m)", "jump_height_m", kTable3Robots, v);
}

Grid Table8(Lookup& lk, const PaperValues& paper, const Sweep& sweep, const std::string& v) {
  return RobotsTable(lk, paper, sweep, "table8",
                     "Table VIII: Maximum distance broad jump (t_f = 0.8 s)", Metric::kDistance,
                     "Maximum distance (m)", "jump_distance_m", kRobotNames, v);
}

// A jump-height grid over the spring (GridOf: Table IV's activation angles
// by stiffnesses, Table V's the other way round), plus a row with the best
// row value per column (engine and paper). `column_head`: a column's
// heading from its label.
Grid HeightGrid(Lookup& lk, const PaperValues& paper, const Sweep& sweep,
                const std::string& table, const std::string& title, const std::string& corner,
                const std::function<std::string(const std::string&)>& column_head,
                const std::string& best_label, const std::string& engine_version) {
  const CellGrid cg = GridOf(table, sweep);
  const std::vector<std::string>& rows = cg.rows;
  const std::vector<std::string>& cols = cg.cols;
  Grid g;
  g.title = title;
  g.corner = corner;
  for (const auto& c : cols) g.columns.push_back(column_head(c));
  std::vector<std::vector<Outcome>> got(rows.size());
  std::vector<std::vector<std::optional<double>>> paper_value(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) {
    g.row_labels.push_back(rows[r]);
    g.cells.emplace_back();
    for (const auto& c : cols) {
      got[r].push_back(lk.Get(cg.at.at({rows[r], c}), Metric::kHeight));
      paper_value[r].push_back(paper.At({table, rows[r], c}));
      g.cells[r].push_back(
          {got[r].back().value, Entry::Paper(paper_value[r].back()), got[r].back().key});
    }
  }
  g.row_labels.push_back(best_label);
  g.cells.emplace_back();
  for (size_t c = 0; c < cols.size(); ++c) {
    int eb = -1, pb = -1, ok = 0;
    for (size_t r = 0; r < rows.size(); ++r) {
      if (got[r][c].ok()) {
        ++ok;
        if (eb < 0 || got[r][c].value.number > got[eb][c].value.number) eb = static_cast<int>(r);
      }
      if (paper_value[r][c] && (pb < 0 || *paper_value[r][c] > *paper_value[pb][c])) {
        pb = static_cast<int>(r);
      }
    }
    Cell cell;
    cell.engine = eb < 0 ? Entry::NotAvailable(Entry::Why::kNoOkCell)
                         : Entry::Best(rows[eb], got[eb][c].value.number, ok,
                                       static_cast<int>(rows.size()));
    cell.paper = pb < 0 ? Entry::NotAvailable() : Entry::Best(rows[pb], *paper_value[pb][c]);
    if (eb >= 0) cell.run = got[eb][c].key;
    g.cells.back().push_back(cell);
  }
  g.notes = lk.SettingsNotes(engine_version);
  return g;
}

Grid Table4(Lookup& lk, const PaperValues& paper, const Sweep& sweep, const std::string& v) {
  return HeightGrid(lk, paper, sweep, "table4",
                    "Table IV: Activation moment angle optimization for selected stiffness "
                    "(jump height, m)",
                    "Activation angle (°)", [](const std::string& k) { return "k=" + k; },
                    "Best θ0 (°) per k", v);
}

Grid Table5(Lookup& lk, const PaperValues& paper, const Sweep& sweep, const std::string& v) {
  return HeightGrid(lk, paper, sweep, "table5",
                    "Table V: Stiffness optimization for selected activation angles (jump height, m)",
                    "Stiffness (N/m)", [](const std::string& a) { return "θ0=" + a + "°"; },
                    "Best k (N/m) per θ0", v);
}

// The engine's link masses (kg) of the mass sets Table VII's sweep runs.
Grid Table6(const PaperValues& paper, const Sweep& table7, const std::string& v) {
  Grid g;
  g.title = "Table VI: Selected link masses set (kg)";
  g.corner = "Link";
  g.columns = ToGrid(table7, kRobot, kMasses).cols;
  const std::vector<std::pair<std::string, std::string>> links = {
      {"Trunk", "trunk"}, {"Thigh", "thigh"}, {"Calf", "calf"}, {"Foot", "foot"}};
  std::vector<MassSet> sets;
  for (const auto& s : g.columns) sets.push_back(MassSetByName(s));
  std::vector<double> engine_total(sets.size(), 0), paper_total(sets.size(), 0);
  for (size_t l = 0; l < links.size(); ++l) {
    g.row_labels.push_back(links[l].first);
    g.cells.emplace_back();
    for (size_t s = 0; s < sets.size(); ++s) {
      const MassSet& m = sets[s];
      const double e = l == 0 ? m.trunk_kg : l == 1 ? m.thigh_kg : l == 2 ? m.calf_kg : m.foot_kg;
      const auto p = paper.At({"table6", g.columns[s], links[l].second});
      engine_total[s] += e;
      paper_total[s] += p.value_or(0);
      g.cells.back().push_back(
          {Entry::Number(e, Unit::kKilogram, kShortest), Entry::Paper(p, Unit::kKilogram, kShortest)});
    }
  }
  g.row_labels.push_back("Total");
  g.cells.emplace_back();
  for (size_t s = 0; s < sets.size(); ++s) {
    g.cells.back().push_back({Entry::Number(engine_total[s], Unit::kKilogram, kShortest),
                              Entry::Number(paper_total[s], Unit::kKilogram, kShortest)});
  }
  g.notes = {"Engine: the mass sets the engine uses (masses = \"" + g.columns.front() + "\" ... \"" +
                 g.columns.back() + "\"); no runs involved",
             "Report by " + v};
  return g;
}

// Mass sets (rows) by robots (columns), then each spring robot's ratio to
// the conventional robot.
Grid Table7(Lookup& lk, const PaperValues& paper, const Sweep& sweep, const std::string& v) {
  const CellGrid cg = GridOf("table7", sweep);
  Grid g;
  g.title = "Table VII: Maximum height jumps for selected link masses (jump height, m)";
  g.corner = "Link masses set";
  g.columns = cg.cols;
  const auto robot_of = [&](const std::string& col) { return cg.at.at({cg.rows[0], col}).robot; };
  std::optional<std::string> conventional;  // its column
  std::vector<std::string> ratios;          // the spring robots' columns
  for (const auto& col : cg.cols) {
    if (robot_of(col) == "conventional") conventional = col;
  }
  for (const auto& col : cg.cols) {
    if (conventional && robot_of(col) != "conventional") ratios.push_back(col);
  }
  for (const auto& col : ratios) g.columns.push_back("Ratio " + robot_of(col) + "/conventional");
  for (const auto& set : cg.rows) {
    g.row_labels.push_back(set);
    g.cells.emplace_back();
    std::map<std::string, Outcome> got;
    std::map<std::string, std::optional<double>> paper_value;
    for (const auto& col : cg.cols) {
      const std::string robot = robot_of(col);
      got[col] = lk.Get(cg.at.at({set, col}), Metric::kHeight);
      paper_value[col] = paper.At({"table7", set, robot});
      g.cells.back().push_back({got[col].value, Entry::Paper(paper_value[col]), got[col].key});
    }
    for (const auto& col : ratios) {
      g.cells.back().push_back({Ratio(got[col], got[*conventional], robot_of(col), "conventional"),
                                PaperRatio(paper_value[col], paper_value[*conventional])});
    }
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

std::string TableSweepFile(const std::string& table) {
  if (table == "table6") return "table7.json";
  if (std::find(TableNames().begin(), TableNames().end(), table) == TableNames().end()) {
    throw std::invalid_argument("unknown report table '" + table + "' (table3 ... table8)");
  }
  return table + ".json";
}

Sweep LoadTableSweep(const std::string& sweeps_dir, const std::string& table) {
  const std::string file = TableSweepFile(table);
  if (!sweeps_dir.empty()) return LoadSweep(sweeps_dir + "/" + file);
  const std::string* text = BuiltInSweepFile(file);
  if (!text) throw std::invalid_argument("no built-in sweep file '" + file + "'");
  return LoadSweepText(*text, "sweeps/" + file);
}

bool TableUsesRuns(const std::string& table) { return table != "table6"; }

std::vector<CellSpec> TableCells(const std::string& table, const Sweep& sweep) {
  if (table == "table3" || table == "table8") return CellsOf(sweep);
  if (!TableUsesRuns(table)) return {};
  const CellGrid g = GridOf(table, sweep);
  std::vector<CellSpec> cells;
  for (const auto& row : g.rows) {
    for (const auto& col : g.cols) cells.push_back(g.at.at({row, col}));
  }
  return cells;
}

Grid BuildPaperTable(const std::string& table, const Sweep& sweep, Lookup& lk,
                     const PaperValues& paper, const std::string& engine_version) {
  if (table == "table3") return Table3(lk, paper, sweep, engine_version);
  if (table == "table4") return Table4(lk, paper, sweep, engine_version);
  if (table == "table5") return Table5(lk, paper, sweep, engine_version);
  if (table == "table6") return Table6(paper, sweep, engine_version);
  if (table == "table7") return Table7(lk, paper, sweep, engine_version);
  if (table == "table8") return Table8(lk, paper, sweep, engine_version);
  throw std::invalid_argument("unknown report table '" + table + "' (table3 ... table8)");
}

}  // namespace jumpsweep::report
