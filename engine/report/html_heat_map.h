// Heat maps for the HTML report: HTML tables with colored cells, each cell
// a link to its run's page, the best cell outlined (class "best"), a colour
// scale in m under each.
#pragma once

#include <string>

#include "engine/report/format.h"
#include "engine/report/html_codesign.h"
#include "engine/store/report_reads.h"

namespace jumpsweep::report {

// A paper table's run cells colored by the engine's value (marked cells
// grey); rows without runs and "Best ..." rows are left out.
std::string GridHeatMap(const Grid& g);

// Every sweep in the database whose runs differ in exactly two run keys
// (e.g. a k x θ0 grid): one heat map each, the first key (in the sweep's
// order) along the rows, the value the run's task performance (m); cells
// that are not ok show their status. "" when there is none. Each of
// `optima` of the map's task, robot and mass set whose design holds both
// keys (a co-design winner's k and θ0 on a k x θ0 landscape) is marked ◆ in
// the cell nearest its design, a link to its run, and listed under the map.
std::string SweepHeatMaps(const store::ReportReads& reads,
                          const std::vector<CodesignOptimum>& optima);

}  // namespace jumpsweep::report
