// Paper-comparison reports: each of the paper's Tables III-VIII in its own
// layout, every cell showing the engine's value beside the paper's value.
//
//   lookup.h        the runs in the database behind each cell (outcomes, notes)
//   paper_tables.h  the tables, their cells and axes taken from sweeps/tableN.json
//   paper_values.h  the paper's numbers (reports/paper_values.json)
//   cell.h          a cell's entries, typed: a number in its unit, or why there is none
//   format.h        Markdown, CSV and LaTeX, and an entry's text
//
// A cell whose run is absent, pending or running is `missing`; one whose run
// failed or is infeasible is `failed` / `infeasible`; those cells never show
// an engine number. Each table states the runs' settings (search budget,
// starts, solver.max_iterations, solver.function_tolerance) and engine version.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/report/format.h"        // FormatNames(): the formats RenderReport accepts
#include "engine/report/paper_tables.h"  // TableNames(): the tables it accepts, in order
#include "engine/store/report_reads.h"

namespace jumpsweep::report {

// One table (`table3` ... `table8`) in `format` (`md`, `csv`, `tex`).
// `paper_values` is reports/paper_values.json; `sweeps_dir` holds the
// tables' sweep files (sweeps/table3.json ... table8.json), which give each
// table its cells (empty: the copies built into the binary). `engine_version` is the version of the binary rendering
// the report (runs carry their own). Throws std::invalid_argument for an
// unknown table or format, SpecError for a sweep file that cannot be loaded
// or does not have its table's shape.
std::string RenderReport(const store::ReportReads& reads, const std::string& table,
                         const std::string& format, const nlohmann::json& paper_values,
                         const std::string& sweeps_dir, const std::string& engine_version);

// Every table, in order, separated by blank lines.
std::string RenderAll(const store::ReportReads& reads, const std::string& format,
                      const nlohmann::json& paper_values, const std::string& sweeps_dir,
                      const std::string& engine_version);

}  // namespace jumpsweep::report
