// The report's data built into the binary (engine/report/embedded.cmake):
// the paper's values, the tables' sweep files and the HTML report's assets,
// as they were in the source tree at configure time.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace jumpsweep::report {

// reports/paper_values.json.
const std::string& BuiltInPaperValues();

// sweeps/<name> (table3.json ... table8.json), or nullptr if not built in.
const std::string* BuiltInSweepFile(const std::string& name);

// engine/report/assets/* as (file name, text), sorted by name: the HTML
// report's shared style sheet and script (report.css, report.js), written
// into DIR/assets/ once per report.
const std::vector<std::pair<std::string, std::string>>& BuiltInReportAssets();

}  // namespace jumpsweep::report
