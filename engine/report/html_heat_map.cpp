#include "engine/report/html_heat_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "engine/report/html_run_data.h"
#include "engine/report/html_text.h"
#include "engine/report/stored_value.h"
#include "engine/store/stored_input.h"
#include "engine/result/status.h"

namespace jumpsweep::report {
namespace {

using nlohmann::json;

// A run's value in m in a cell, as the cell shows it (ShownNumber), if it
// has one (a value marked not performed is still the engine's value; a
// best, a time or a ratio is no cell's value).
bool CellNumber(const Cell& c, double* v) {
  if (c.run.empty() || c.engine.kind != Entry::Kind::kNumber || c.engine.unit != Unit::kMetre) {
    return false;
  }
  *v = ShownNumber(c.engine);
  return true;
}

// White (lowest) to blue (highest).
std::string HeatColor(double f) {
  const int r = static_cast<int>(std::lround(255 - 190 * f));
  const int g = static_cast<int>(std::lround(255 - 120 * f));
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", r, g, 255);
  return buf;
}

// A co-design optimum marked in a heat map's cell: its run and what the
// mark's tooltip says.
struct Mark {
  std::string key, title;
};

// One heat map: `cells[r][c]` (a cell with no run is blank); `marks[{r, c}]`
// are drawn in their cells as a linked diamond, `note` (HTML) follows the scale.
std::string HeatTable(const std::string& caption, const std::string& corner,
                      const std::vector<std::string>& columns,
                      const std::vector<std::string>& row_labels,
                      const std::vector<std::vector<Cell>>& cells,
                      const std::multimap<std::pair<size_t, size_t>, Mark>& marks = {},
                      const std::string& note = "") {
  double lo = INFINITY, hi = -INFINITY, v = 0;
  const Cell* best = nullptr;  // the highest value (first in row order on a tie)
  for (const auto& row : cells) {
    for (const Cell& c : row) {
      if (!CellNumber(c, &v)) continue;
      lo = std::min(lo, v);
      if (v > hi) hi = v, best = &c;
    }
  }
  std::ostringstream out;
  out << "<table class=\"heat\">\n<caption>Heat map: " << HtmlEscape(caption) << " (white "
      << (std::isfinite(lo) ? Fixed(lo, 4) : "-") << ", blue "
      << (std::isfinite(hi) ? Fixed(hi, 4) : "-") << "; click a cell for its run)</caption>\n"
      << "<thead><tr><th scope=\"col\">" << HtmlEscape(corner) << "</th>";
  for (const auto& c : columns) out << "<th scope=\"col\">" << HtmlEscape(c) << "</th>";
  out << "</tr></thead>\n<tbody>\n";
  for (size_t r = 0; r < cells.size(); ++r) {
    out << "<tr><th scope=\"row\">" << HtmlEscape(row_labels[r]) << "</th>";
    for (size_t j = 0; j < cells[r].size(); ++j) {
      const Cell& c = cells[r][j];
      std::string marked;  // the co-design optima nearest this cell
      const auto [from, to] = marks.equal_range({r, j});
      for (auto m = from; m != to; ++m) {
        marked += " <a class=\"codesign\" href=\"runs/" + Key12(m->second.key) + ".html\" title=\"" +
                  HtmlEscape(m->second.title) + "\">◆</a>";
      }
      if (c.run.empty()) {
        out << "<td>" << marked << "</td>";
        continue;
      }
      const bool number = CellNumber(c, &v);
      const double f = number && hi > lo ? (v - lo) / (hi - lo) : 1.0;
      out << "<td" << (&c == best ? " class=\"best\" title=\"the best cell\"" : "")
          << " style=\"background:" << (number ? HeatColor(f) : std::string("#ddd"))
          << "\"><a href=\"runs/" << Key12(c.run) << ".html\">" << HtmlEscape(EntryText(c.engine))
          << "</a>" << marked << "</td>";
    }
    out << "</tr>\n";
  }
  out << "</tbody>\n</table>\n";
  // The colour scale, in the task's unit (m: jump height or distance).
  if (std::isfinite(lo)) {
    out << "<div class=\"heat-scale\"><span>" << Fixed(lo, 4) << " m</span><span class=\"bar\"></span><span>"
        << Fixed(hi, 4) << " m</span><span>(the best cell outlined; grey: no feasible motion)</span></div>\n";
  }
  return out.str() + note;
}

std::string ValueText(const json& v) {
  return v.is_string() ? v.get<std::string>() : v.is_number() ? Short(v.get<double>()) : v.dump();
}

// The index of the value in `labels` (numbers as text) nearest `x`; npos
// when a label is not a number.
size_t Nearest(const std::vector<std::string>& labels, double x) {
  size_t best = std::string::npos;
  double gap = INFINITY;
  for (size_t i = 0; i < labels.size(); ++i) {
    char* end = nullptr;
    const double v = std::strtod(labels[i].c_str(), &end);
    if (end == labels[i].c_str() || *end != '\0') return std::string::npos;
    if (std::fabs(v - x) < gap) gap = std::fabs(v - x), best = i;
  }
  return best;
}

// The co-design optima over a landscape's two axes: each optimum of the
// landscape's task, robot and mass set whose design holds both axis keys,
// marked in the cell nearest its values; the note lists them with their
// design and value.
std::string MarkOptima(const std::vector<CodesignOptimum>& optima, const json& landscape,
                       const std::vector<std::string>& axes, const std::vector<std::string>& rows,
                       const std::vector<std::string>& cols,
                       std::multimap<std::pair<size_t, size_t>, Mark>* marks) {
  std::string note;
  for (const CodesignOptimum& o : optima) {
    bool same = true;
    for (const char* k : {"task", "robot", "masses"}) same = same && o.spec.value(k, json()) == landscape.value(k, json());
    const json& d = o.design;
    if (!same || !d.contains(axes[0]) || !d.contains(axes[1]) || !d[axes[0]].is_number() ||
        !d[axes[1]].is_number()) {
      continue;
    }
    const size_t r = Nearest(rows, d[axes[0]].get<double>()), c = Nearest(cols, d[axes[1]].get<double>());
    if (r == std::string::npos || c == std::string::npos) continue;
    const std::string what = Key12(o.key) + " (" + RunLabel(o.spec) + "): " + Fixed(o.value_m, 4) + " m";
    marks->emplace(std::make_pair(r, c), Mark{o.key, "co-design optimum " + what});
    note += "<li><a class=\"codesign\" href=\"runs/" + Key12(o.key) + ".html\">◆ " + HtmlEscape(what) +
            "</a> at " + DesignHtml(d) + "</li>\n";
  }
  if (note.empty()) return "";
  return "<ul class=\"notes codesign-optima\">\n<li>◆ the co-design optimum of these keys (its design "
         "free, the motion optimized with it), in the cell nearest its design:</li>\n" + note + "</ul>\n";
}

}  // namespace

std::string GridHeatMap(const Grid& g) {
  std::vector<std::string> labels;
  std::vector<std::vector<Cell>> cells;
  for (size_t r = 0; r < g.cells.size(); ++r) {
    const bool has_run = std::any_of(g.cells[r].begin(), g.cells[r].end(),
                                     [](const Cell& c) { return !c.run.empty(); });
    if (!has_run || g.row_labels[r].rfind("Best", 0) == 0) continue;
    labels.push_back(g.row_labels[r]);
    cells.push_back(g.cells[r]);
  }
  return HeatTable(g.title + " (engine)", g.corner, g.columns, labels, cells);
}

std::string SweepHeatMaps(const store::ReportReads& reads,
                          const std::vector<CodesignOptimum>& optima) {
  const store::Table t = reads.SweepCells();
  struct Run {
    std::string key, status;
    json spec;
    Entry value;  // the performance, or why there is none
  };
  std::map<std::string, std::vector<Run>> sweeps;
  std::map<std::string, std::string> titles;
  for (const auto& row : t.rows) {
    Run r{Text(row[2]), Text(row[3]), store::ParseStoredJsonOrDiscarded(Text(row[4])), {}};
    if (!r.spec.is_object()) continue;
    const auto* perf = std::get_if<double>(&row[5]);
    // A value for an ok run with one; missing for one without, or not
    // finished; else the status (infeasible, failed).
    const std::optional<RunStatus> st = ParseRunStatus(r.status);
    r.value = st && *st == RunStatus::kOk && perf ? Entry::Metres(*perf)
              : st                                 ? Entry::Without(*st)
                                                   : Entry::Without(Entry::Kind::kMissing);
    titles[Text(row[0])] = Text(row[1]);
    sweeps[Text(row[0])].push_back(std::move(r));
  }
  std::ostringstream out;
  for (const auto& [name, runs] : sweeps) {
    // The keys whose values differ between the runs, in the first run's key order.
    std::vector<std::string> axes;
    for (const auto& [k, v] : runs.front().spec.items()) {
      for (const Run& r : runs) {
        if (!r.spec.contains(k) || r.spec.at(k) != v) {
          axes.push_back(k);
          break;
        }
      }
    }
    if (axes.size() != 2) continue;
    std::vector<std::string> rows, cols;
    std::map<std::pair<std::string, std::string>, Cell> at;
    for (const Run& r : runs) {
      const std::string a = ValueText(r.spec.value(axes[0], json())),
                        b = ValueText(r.spec.value(axes[1], json()));
      if (std::find(rows.begin(), rows.end(), a) == rows.end()) rows.push_back(a);
      if (std::find(cols.begin(), cols.end(), b) == cols.end()) cols.push_back(b);
      at.emplace(std::make_pair(a, b), Cell{r.value, Entry::NotAvailable(), r.key});  // no paper value
    }
    std::vector<std::vector<Cell>> cells(rows.size(), std::vector<Cell>(cols.size()));
    for (size_t i = 0; i < rows.size(); ++i) {
      for (size_t j = 0; j < cols.size(); ++j) {
        const auto it = at.find({rows[i], cols[j]});
        if (it != at.end()) cells[i][j] = it->second;
      }
    }
    std::vector<std::string> col_labels;
    for (const auto& c : cols) col_labels.push_back(axes[1] + "=" + c);
    std::multimap<std::pair<size_t, size_t>, Mark> marks;
    const std::string note = MarkOptima(optima, runs.front().spec, axes, rows, cols, &marks);
    out << HeatTable("sweep " + name + (titles[name].empty() ? "" : ": " + titles[name]) +
                         " (task performance, m)",
                     axes[0], col_labels, rows, cells, marks, note);
  }
  return out.str();
}

}  // namespace jumpsweep::report
