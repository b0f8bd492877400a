// The report's data built into the binary (engine/report/embedded.cmake):
// the paper's values and the tables' sweep files, as they were in the source
// tree at configure time.
#pragma once

#include <string>

namespace jumpsweep::report {

// reports/paper_values.json.
const std::string& BuiltInPaperValues();

// sweeps/<name> (table3.json ... table8.json), or nullptr if not built in.
const std::string* BuiltInSweepFile(const std::string& name);

}  // namespace jumpsweep::report
