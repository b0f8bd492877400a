// Validation tables (docs/validation.md): for each cell of one of the
// paper's tables, its stored value beside the re-simulations of
// `jumpsweep validate` (schema/003_validation.sql): the motion at h, h/2 and
// h/4 with the observed order of convergence, the worst case over the
// uncertain parameters, and the MuJoCo replay.
//
// Cells are found by their spec values, as the paper tables do (report.h).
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

// One validation table in `format` (md or csv). Throws std::invalid_argument
// for an unknown table or format.
std::string RenderValidationReport(const store::ReportReads& reads, const std::string& table,
                                   const std::string& format, double drift_threshold);

}  // namespace jumpsweep::report
