// Validation tables (docs/validation.md): for each cell of one of the
// paper's tables, its stored value beside the re-simulations of
// `jumpsweep validate` (schema/003_validation.sql): the motion at h, h/2 and
// h/4 with the observed order of convergence, the worst case over the
// uncertain parameters, and the MuJoCo replay.
//
// A validation table's cells are its paper table's (TableCells, from the
// table's sweep file), each the run the paper table shows (FindCellRun).
// A cell whose value moves by more than `drift_threshold` (relative) at h/4,
// or in MuJoCo, is flagged; a cell validated before its stored value
// changed (cross-seeding improves values in place) is marked stale.
#pragma once

#include <string>
#include <vector>

#include "engine/store/report_reads.h"

namespace jumpsweep::report {

// validation3, validation4, validation5, validation7, validation8.
const std::vector<std::string>& ValidationTableNames();

// One validation table in `format` (md or csv). `sweeps_dir` holds the
// tables' sweep files as for RenderReport (report.h; empty: the copies built
// into the binary). Throws std::invalid_argument for an unknown table or
// format, SpecError for a sweep file that cannot be loaded.
std::string RenderValidationReport(const store::ReportReads& reads, const std::string& table,
                                   const std::string& format, double drift_threshold,
                                   const std::string& sweeps_dir);

}  // namespace jumpsweep::report
