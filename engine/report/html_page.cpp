#include "engine/report/html_page.h"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "engine/common/output_file.h"
#include "engine/report/embedded.h"
#include "engine/report/html_compare.h"
#include "engine/report/html_heat_map.h"
#include "engine/report/html_run_page.h"
#include "engine/report/html_text.h"
#include "engine/report/lookup.h"
#include "engine/report/paper_tables.h"
#include "engine/report/paper_values.h"
#include "engine/store/sweep_status.h"
#include "engine/sweep/sweep.h"
#include "engine/result/status.h"

namespace jumpsweep::report {
namespace {

// The engine's entry is marked when it stands in for a number, or is a
// value the torque-limited robot does not perform.
std::string CellHtml(const Cell& c) {
  const bool mark = !c.engine.HasNumber() || c.engine.not_performed;
  std::string engine = "<span class=\"engine" + std::string(mark ? " mark" : "") +
                       "\">" + HtmlEscape(EntryText(c.engine)) + "</span>";
  if (!c.run.empty()) {
    engine = "<a href=\"runs/" + Key12(c.run) + ".html\">" + engine + "</a>";
  }
  return engine + " <span class=\"paper\">(paper <span class=\"paper-value\">" +
         HtmlEscape(EntryText(c.paper)) + "</span>)</span>";
}

std::string StatusSection(const store::Store& store) {
  std::ostringstream out;
  out << "<h2 id=\"status\">Sweeps: status</h2>\n<table>\n<caption>Runs per sweep and "
         "status</caption>\n<thead><tr><th scope=\"col\">sweep</th><th scope=\"col\">title</th>"
         "<th scope=\"col\">runs</th>";
  const RunStatus statuses[] = {RunStatus::kOk, RunStatus::kInfeasible, RunStatus::kFailed,
                                RunStatus::kPending, RunStatus::kRunning};
  for (RunStatus s : statuses) out << "<th scope=\"col\">" << StatusName(s) << "</th>";
  out << "<th scope=\"col\">wall time (s)</th></tr></thead>\n<tbody>\n";
  const std::vector<store::SweepStatus> sweeps = store::SweepStatuses(store);
  for (const auto& s : sweeps) {
    out << "<tr><th scope=\"row\">" << HtmlEscape(s.name.empty() ? "(no sweep)" : s.name)
        << "</th><td>" << HtmlEscape(s.title) << "</td><td>" << s.total << "</td>";
    for (RunStatus st : statuses) {
      const auto it = s.counts.find(StatusName(st));
      out << "<td>" << (it == s.counts.end() ? 0 : it->second) << "</td>";
    }
    out << "<td>" << Fixed(s.wall_time_s, 1) << "</td></tr>\n";
  }
  out << "</tbody>\n</table>\n";
  out << "<table>\n<caption>Failures and infeasible runs, with their reasons</caption>\n"
         "<thead><tr><th scope=\"col\">run</th><th scope=\"col\">status</th>"
         "<th scope=\"col\">reason</th></tr></thead>\n<tbody>\n";
  const store::Table bad = store::ReportReads(store).UnsuccessfulRuns();
  for (const auto& row : bad.rows) {
    const std::string key = store::ValueToString(row[0]);
    out << "<tr><td><a href=\"runs/" << Key12(key) << ".html\">" << Key12(key) << "</a></td><td>"
        << HtmlEscape(store::ValueToString(row[1])) << "</td><td>"
        << HtmlEscape(store::ValueToString(row[2])) << "</td></tr>\n";
  }
  if (bad.rows.empty()) out << "<tr><td colspan=\"3\">none</td></tr>\n";
  return out.str() + "</tbody>\n</table>\n";
}

std::string ProvenanceSection(const store::ReportReads& reads, const std::string& engine_version) {
  std::ostringstream out;
  out << "<h2 id=\"provenance\">Provenance</h2>\n<p>Report written by jumpsweep "
      << HtmlEscape(engine_version) << ".</p>\n<table>\n<caption>Engine versions and commits "
      << "of the finished runs</caption>\n<thead><tr><th scope=\"col\">engine version</th>"
      << "<th scope=\"col\">git commit</th><th scope=\"col\">runs</th></tr></thead>\n<tbody>\n";
  const store::Table t = reads.RunCountsByVersion();
  for (const auto& row : t.rows) {
    out << "<tr><td>" << HtmlEscape(store::ValueToString(row[0])) << "</td><td>"
        << HtmlEscape(store::ValueToString(row[1])) << "</td><td>"
        << store::ValueToString(row[2]) << "</td></tr>\n";
  }
  return out.str() + "</tbody>\n</table>\n";
}

// Through a temporary file and a rename: a failed write (a full disk)
// leaves the previous page whole and throws OutputError naming the file.
void WriteFile(const std::filesystem::path& path, const std::string& text, size_t* bytes) {
  WriteFileAtomically(path.string(), text, "report file");
  *bytes += text.size();
}

}  // namespace

std::string GridHtml(const Grid& g, const std::string& id) {
  std::ostringstream out;
  out << "<table class=\"paper-table\" id=\"" << HtmlEscape(id) << "\">\n<caption>"
      << HtmlEscape(g.title) << "</caption>\n<thead><tr><th scope=\"col\">" << HtmlEscape(g.corner)
      << "</th>";
  for (const auto& c : g.columns) out << "<th scope=\"col\">" << HtmlEscape(c) << "</th>";
  out << "</tr></thead>\n<tbody>\n";
  for (size_t r = 0; r < g.row_labels.size(); ++r) {
    out << "<tr><th scope=\"row\">" << HtmlEscape(g.row_labels[r]) << "</th>";
    for (const Cell& c : g.cells[r]) out << "<td>" << CellHtml(c) << "</td>";
    out << "</tr>\n";
  }
  out << "</tbody>\n</table>\n<ul class=\"notes\">\n";
  for (const auto& n : g.notes) out << "<li>" << HtmlEscape(n) << "</li>\n";
  return out.str() + "</ul>\n";
}

// Rows [begin, end) of "All runs" with their compare boxes and the chooser's
// place (assets/report.js adds its button); `root` leads from the page's
// folder to the report's ("" or "../").
std::string AllRunsTable(const std::vector<RunRow>& runs, size_t begin, size_t end,
                         const std::string& root) {
  std::ostringstream out;
  out << "<p>Tick two or more runs to compare their motions overlaid.</p>\n<div id=\"chooser\" "
         "data-compare=\""
      << root << "compare/chosen.html\"></div>\n<table id=\"all-runs\">\n<caption>Every run in the "
      << "database" << (begin > 0 || end < runs.size() ? ", " + std::to_string(begin + 1) + " to " +
                                                             std::to_string(end)
                                                       : std::string())
      << "</caption>\n<thead><tr><th scope=\"col\">compare</th><th scope=\"col\">run</th><th "
         "scope=\"col\">status</th><th scope=\"col\">task</th><th scope=\"col\">robot</th>"
         "<th scope=\"col\">value (m): height or distance, as the task</th></tr></thead>\n<tbody>\n";
  for (size_t i = begin; i < end; ++i) {
    const RunRow& r = runs[i];
    // The task's performance J_perf: the jump height of a vertical run, the
    // distance of a broad one (a broad run also stores its height). The box
    // is in the page, not made by the script: the script inserting 10,000
    // of them took 2.5 s more. (Its column's header names it.)
    const auto& value = r.performance_m;
    out << "<tr><td><input type=\"checkbox\" value=\"" << Key12(r.key) << "\"></td><td><a href=\""
        << root << "runs/" << Key12(r.key) << ".html\">" << Key12(r.key) << "</a></td><td>"
        << HtmlEscape(StatusName(r.status)) << "</td><td>" << HtmlEscape(r.spec.value("task", ""))
        << "</td><td>" << HtmlEscape(r.spec.value("robot", "")) << "</td><td class=\"value\">"
        << (value && r.status == RunStatus::kOk ? Fixed(*value, 4) : "") << "</td></tr>\n";
  }
  return out.str() + "</tbody>\n</table>\n";
}

HtmlReportStats WriteHtmlReport(const store::Store& store, const std::string& out_dir,
                                const nlohmann::json& paper_values, const std::string& sweeps_dir,
                                const std::string& engine_version, int runs_per_page) {
  if (runs_per_page < 1) throw std::invalid_argument("runs per page must be at least 1");
  const PaperValues paper(paper_values);
  const store::ReportReads reads(store);
  const std::vector<RunRow> runs = LoadRuns(reads);
  std::ostringstream tables, heat, toc;
  std::vector<CompareGroup> groups;  // every paper table's rows and columns of >= 2 runs
  for (const auto& t : TableNames()) {
    const Sweep sweep = LoadTableSweep(sweeps_dir, t);
    const std::vector<RunRow> none;
    Lookup lk(TableUsesRuns(t) ? runs : none);
    const Grid g = BuildPaperTable(t, sweep, lk, paper, engine_version);
    toc << "<li><a href=\"#" << t << "\">" << HtmlEscape(g.title) << "</a></li>\n";
    const std::vector<CompareGroup> compare = CompareGroups(g, t);
    tables << GridHtml(g, t) << CompareLinksHtml(compare);
    groups.insert(groups.end(), compare.begin(), compare.end());
    if (t == "table4" || t == "table5" || t == "table7") heat << GridHeatMap(g);
  }
  std::ostringstream body;
  body << "<h1>jumpsweep report</h1>\n<p>The paper's tables from this database: each cell is "
          "the engine's value (a link to its run) beside the paper's; <span class=\"mark\">"
          "missing</span>, failed and infeasible cells are marked, never filled; a value that "
          "the torque-limited MuJoCo replay does not perform (jumpsweep validate) is marked "
          "(not performed).</p>\n"
       << "<nav><ul>\n"
       << toc.str()
       << "<li><a href=\"#heat\">Heat maps</a></li>\n<li><a href=\"#status\">Status</a></li>\n"
          "<li><a href=\"#provenance\">Provenance</a></li>\n<li><a href=\"#runs\">All runs</a>"
          "</li>\n</ul></nav>\n"
       << "<h2>Tables</h2>\n"
       << tables.str() << "<h2 id=\"heat\">Heat maps: Tables IV, V, VII and every 2-D sweep</h2>\n"
       << heat.str() << SweepHeatMaps(reads, CodesignOptima(reads, runs)) << StatusSection(store)
       << ProvenanceSection(reads, engine_version);

  // Every key is checked before anything is written: a key names a file.
  const std::vector<std::string> keys = reads.RunKeys();
  for (const std::string& key : keys) Key12(key);
  const std::filesystem::path dir(out_dir);
  CreateOutputDirectory((dir / "runs").string(), "the report");
  CreateOutputDirectory((dir / "assets").string(), "the report");
  CreateOutputDirectory((dir / "compare").string(), "the report");
  HtmlReportStats stats;
  for (const auto& [name, text] : BuiltInReportAssets()) WriteFile(dir / "assets" / name, text, &stats.bytes);
  body << "<h2 id=\"runs\">All runs</h2>\n";
  if (runs.size() <= static_cast<size_t>(runs_per_page)) {
    body << AllRunsTable(runs, 0, runs.size(), "") << "<script src=\"assets/report.js\"></script>\n";
  } else {
    // Pages of runs_per_page rows: a 10,000-row table with its boxes takes
    // about 1.8 s to load on its own, and the index stays quick to open.
    CreateOutputDirectory((dir / "all-runs").string(), "the report");
    body << "<p>" << runs.size() << " runs, in pages of " << runs_per_page << ":</p>\n<ul class=\"pages\">\n";
    for (size_t begin = 0, page = 1; begin < runs.size(); begin += runs_per_page, ++page) {
      const size_t end = std::min(runs.size(), begin + static_cast<size_t>(runs_per_page));
      const std::string name = std::to_string(page) + ".html";
      const std::string title = "runs " + std::to_string(begin + 1) + "-" + std::to_string(end);
      body << "<li><a href=\"all-runs/" << name << "\">" << title << "</a></li>\n";
      WriteFile(dir / "all-runs" / name,
                HtmlPage("jumpsweep report: " + title,
                         "<p><a href=\"../index.html#runs\">Back to the report</a></p>\n<h1>All runs: " +
                             title + " of " + std::to_string(runs.size()) + "</h1>\n" +
                             AllRunsTable(runs, begin, end, "../") +
                             "<script src=\"../assets/report.js\"></script>\n",
                         "../"),
                &stats.bytes);
    }
    body << "</ul>\n";
  }
  for (const std::string& key : keys) {
    const RunPage page = RenderRunPage(reads, key);
    WriteFile(dir / "runs" / (Key12(key) + ".html"), page.html, &stats.bytes);
    if (!page.data.empty()) WriteFile(dir / "runs" / (Key12(key) + ".js"), page.data, &stats.bytes);
    ++stats.runs;
  }
  for (const CompareGroup& g : groups) {
    WriteFile(dir / "compare" / (g.name + ".html"), RenderComparePage(g), &stats.bytes);
    ++stats.comparisons;
  }
  WriteFile(dir / "compare" / "chosen.html", RenderChosenComparePage(), &stats.bytes);
  WriteFile(dir / "index.html", HtmlPage("jumpsweep report", body.str(), ""), &stats.bytes);
  return stats;
}

}  // namespace jumpsweep::report
