// The HTML report: DIR/index.html (every paper table with links to the runs
// behind its cells and to its comparison pages, heat maps of the 2-D sweeps,
// the sweeps' status, provenance and settings, every run with a box to
// choose it for a comparison), DIR/runs/<key12>.html (html_run_page.h) with
// its data DIR/runs/<key12>.js, DIR/compare/*.html (html_compare.h) and,
// written once, the shared DIR/assets/report.css and DIR/assets/report.js
// (engine/report/assets/, built into the binary). Nothing is fetched and
// nothing needs a server: a run's data is a script file (html_run_data.h)
// that its page and the comparison pages load with <script src>, from which
// report.js draws the plots, phase timeline, film strip and animation.
// The tables are the same Grids as `report --format md|csv|tex`
// (paper_tables.h), so the numbers are the same.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "engine/report/format.h"
#include "engine/store/report_reads.h"

namespace jumpsweep::report {

// A paper table's grid as an HTML table: each cell the engine's text (a
// link to its run's page when it has a run) beside the paper's, marks
// (missing, failed, infeasible) flagged.
std::string GridHtml(const Grid& g, const std::string& id);

struct HtmlReportStats {
  int runs = 0;        // run pages written
  int comparisons = 0; // comparison pages of the paper tables' rows and columns
  size_t bytes = 0;    // of all files written, the assets included
};

// Writes index.html, runs/*.html and *.js, compare/*.html, all-runs/*.html
// (below) and assets/* into `out_dir` (created). The arguments
// are RenderReport's (report.h). Throws as RenderReport does, and
// OutputError / OutputPathError (engine/common/output_file.h) when a file
// cannot be written; each file is written whole or not at all.
// "All runs" is in index.html up to `runs_per_page` runs, else on pages
// all-runs/1.html, 2.html, ... of that many rows each, which the index lists.
inline constexpr int kRunsPerPage = 1000;
HtmlReportStats WriteHtmlReport(const store::Store& store, const std::string& out_dir,
                                const nlohmann::json& paper_values, const std::string& sweeps_dir,
                                const std::string& engine_version,
                                int runs_per_page = kRunsPerPage);

}  // namespace jumpsweep::report
