// One run's page of the HTML report (runs/<key12>.html), led by a summary
// card (html_run_summary.h) and the motion (a film strip of key frames and
// an animation); then its run, the spec's keys away from their defaults, its
// result and feasibility, every row of its search with its origin (tables
// compact, each with the command that gives its rows in full), its phase
// timeline and six plots of its stored time series, and its validation
// rows. The motion, the timeline and the plots are drawn by the shared
// ../assets/report.js from the run's own data file <key12>.js
// (html_run_data.h), which the comparison pages (html_compare.h) load too.
#pragma once

#include <string>

#include "engine/store/report_reads.h"

namespace jumpsweep::report {

struct RunPage {
  std::string html;  // runs/<key12>.html
  std::string data;  // runs/<key12>.js (RunDataFile), "" when the run has no time series
};

// The page of run `key` and its data file, all from the database. Throws
// std::invalid_argument for a key not in the database.
RunPage RenderRunPage(const store::ReportReads& reads, const std::string& key);

}  // namespace jumpsweep::report
