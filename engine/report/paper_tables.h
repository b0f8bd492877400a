// The paper's Tables III-VIII, each in the paper's layout, every cell the
// engine's value beside the paper's.
//
// A table's cells, their order and its axes (stiffnesses, angles, mass sets,
// robots) are the runs of the sweep that computes it, sweeps/tableN.json:
// changing a sweep file changes its table, and nothing in here repeats its
// values. What the code holds is the paper's layout: which key runs along
// the rows, the captions and the labels. The paper's numbers come from
// PaperValues (reports/paper_values.json).
#pragma once

#include <string>
#include <vector>

#include "engine/report/format.h"
#include "engine/report/lookup.h"
#include "engine/report/paper_values.h"
#include "engine/sweep/sweep.h"

namespace jumpsweep::report {

const std::vector<std::string>& TableNames();  // table3 ... table8

// The sweep file (in the sweeps folder) whose runs are the table's cells:
// tableN.json, and for Table VI (the link-mass sets) table7.json, whose mass
// sets they are. Throws std::invalid_argument for an unknown table.
std::string TableSweepFile(const std::string& table);

// The table's sweep: TableSweepFile in `sweeps_dir`, or with an empty
// `sweeps_dir` the copy built into the binary (named "sweeps/tableN.json").
Sweep LoadTableSweep(const std::string& sweeps_dir, const std::string& table);

// Whether the table shows runs (Table VI shows only the engine's mass sets).
bool TableUsesRuns(const std::string& table);

// The cells of `table`'s runs, taken from `sweep` (loaded from
// TableSweepFile) as BuildPaperTable lays them out, row by row (Tables III
// and VIII: the sweep's order; Table VI: none). The validation tables list
// these cells. Throws as BuildPaperTable does.
std::vector<CellSpec> TableCells(const std::string& table, const Sweep& sweep);

// `table` from `sweep` (loaded from TableSweepFile), the runs behind `lk`
// and the paper's values. `engine_version`: the binary rendering the report.
// Throws std::invalid_argument for an unknown table, SpecError when the
// sweep does not have the table's shape (e.g. Table IV's grid has a hole).
Grid BuildPaperTable(const std::string& table, const Sweep& sweep, Lookup& lk,
                     const PaperValues& paper, const std::string& engine_version);

}  // namespace jumpsweep::report
