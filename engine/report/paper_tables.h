// The paper's Tables III-VIII, each in the paper's layout, every cell the
// engine's value beside the paper's. The paper's numbers come from
// PaperValues (reports/paper_values.json).
#pragma once

#include <string>
#include <vector>

#include "engine/report/format.h"
#include "engine/report/lookup.h"
#include "engine/report/paper_values.h"

namespace jumpsweep::report {

const std::vector<std::string>& TableNames();  // table3 ... table8

// Whether the table shows runs (Table VI shows only the engine's mass sets).
bool TableUsesRuns(const std::string& table);

// `table` from the runs behind `lk` and the paper's values. `engine_version`:
// the binary rendering the report. Throws std::invalid_argument for an
// unknown table.
Grid BuildPaperTable(const std::string& table, Lookup& lk, const PaperValues& paper,
                     const std::string& engine_version);

}  // namespace jumpsweep::report
