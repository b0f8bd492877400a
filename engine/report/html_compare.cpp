#include "engine/report/html_compare.h"

#include <algorithm>
#include <sstream>

#include "engine/report/html_text.h"

namespace jumpsweep::report {
namespace {

// The page: its title, a sentence, the placeholder report.js draws into
// (data-runs: the runs' key12s, comma-separated; empty: the address's "#").
std::string ComparePage(const std::string& title, const std::string& what, const std::string& key12s) {
  std::ostringstream body;
  body << "<p><a href=\"../index.html\">Back to the report</a></p>\n<h1>Compare: " << HtmlEscape(title)
       << "</h1>\n<p>" << what << " Each run's joint angles, torques and power (a plot per joint, "
       << "a line per run) and its COM height on one time axis, its key frames at one scale; the "
       << "legend links each run's page.</p>\n<div id=\"compare\" data-runs=\"" << key12s << "\"></div>\n"
       << "<noscript><p class=\"mark\">The comparison needs assets/report.js.</p></noscript>\n"
       << "<script src=\"../assets/report.js\"></script>\n";
  return HtmlPage("jumpsweep compare: " + title, body.str(), "../");
}

}  // namespace

std::vector<CompareGroup> CompareGroups(const Grid& g, const std::string& table) {
  std::vector<CompareGroup> groups;
  const auto add = [&](const std::string& kind, size_t index, const std::string& label,
                       const std::vector<const Cell*>& cells) {
    CompareGroup group;
    for (const Cell* c : cells) {
      if (!c->run.empty() && std::find(group.keys.begin(), group.keys.end(), c->run) == group.keys.end()) {
        group.keys.push_back(c->run);
      }
    }
    if (group.keys.size() < 2) return;
    for (const CompareGroup& other : groups) {
      if (other.keys == group.keys) return;
    }
    group.name = table + "-" + (kind == "row" ? "row" : "col") + std::to_string(index + 1);
    const std::string named = g.corner.empty() ? label : g.corner + " " + label;
    group.title = g.title + ", " + kind + " " + named;
    group.link = kind + " " + named;
    groups.push_back(std::move(group));
  };
  for (size_t r = 0; r < g.cells.size(); ++r) {
    if (g.row_labels[r].rfind("Best", 0) == 0) continue;
    std::vector<const Cell*> cells;
    for (const Cell& c : g.cells[r]) cells.push_back(&c);
    add("row", r, g.row_labels[r], cells);
  }
  for (size_t c = 0; c < g.columns.size(); ++c) {
    std::vector<const Cell*> cells;
    for (size_t r = 0; r < g.cells.size(); ++r) {
      if (g.row_labels[r].rfind("Best", 0) != 0 && c < g.cells[r].size()) cells.push_back(&g.cells[r][c]);
    }
    add("column", c, g.columns[c], cells);
  }
  return groups;
}

std::string CompareLinksHtml(const std::vector<CompareGroup>& groups) {
  if (groups.empty()) return "";
  std::string out = "<p class=\"compare\">Compare the runs overlaid:";
  for (size_t i = 0; i < groups.size(); ++i) {
    out += std::string(i ? "," : "") + " <a href=\"compare/" + groups[i].name + ".html\">" +
           HtmlEscape(groups[i].link) + "</a> (" + std::to_string(groups[i].keys.size()) + ")";
  }
  return out + "</p>\n";
}

std::string RenderComparePage(const CompareGroup& group) {
  std::string key12s;
  for (const std::string& k : group.keys) key12s += (key12s.empty() ? "" : ",") + Key12(k);
  return ComparePage(group.title, "The " + std::to_string(group.keys.size()) +
                                      " runs of this row or column of the paper table.", key12s);
}

std::string RenderChosenComparePage() {
  return ComparePage("the chosen runs",
                     "The runs chosen in the report's <a href=\"../index.html#runs\">All runs</a> table "
                     "(the run keys after <code>#</code> in this page's address, comma-separated).",
                     "");
}

}  // namespace jumpsweep::report
