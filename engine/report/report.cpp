#include "engine/report/report.h"

#include <algorithm>
#include <stdexcept>

#include "engine/report/format.h"
#include "engine/report/lookup.h"
#include "engine/report/paper_tables.h"
#include "engine/report/paper_values.h"
#include "engine/sweep/sweep.h"

namespace jumpsweep::report {

std::string RenderReport(const store::ReportReads& reads, const std::string& table,
                         const std::string& format, const nlohmann::json& paper_values,
                         const std::string& sweeps_dir, const std::string& engine_version) {
  const auto& formats = FormatNames();
  if (std::find(formats.begin(), formats.end(), format) == formats.end()) {
    throw std::invalid_argument("unknown report format '" + format + "' (md, csv or tex)");
  }
  const Sweep sweep = LoadTableSweep(sweeps_dir, table);
  const std::vector<RunRow> runs = TableUsesRuns(table) ? LoadRuns(reads) : std::vector<RunRow>{};
  Lookup lk(runs);
  return Render(BuildPaperTable(table, sweep, lk, PaperValues(paper_values), engine_version), format);
}

std::string RenderAll(const store::ReportReads& reads, const std::string& format,
                      const nlohmann::json& paper_values, const std::string& sweeps_dir,
                      const std::string& engine_version) {
  std::string out;
  for (const auto& t : TableNames()) {
    if (!out.empty()) out += "\n";
    out += RenderReport(reads, t, format, paper_values, sweeps_dir, engine_version);
  }
  return out;
}

}  // namespace jumpsweep::report
