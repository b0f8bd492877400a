// Heat maps for the HTML report: HTML tables with colored cells, each cell
// a link to its run's page.
#pragma once

#include <string>

#include "engine/report/format.h"
#include "engine/store/store.h"

namespace jumpsweep::report {

// A paper table's run cells colored by the engine's value (marked cells
// grey); rows without runs and "Best ..." rows are left out.
std::string GridHeatMap(const Grid& g);

// Every sweep in the database whose runs differ in exactly two run keys
// (e.g. a k x θ0 grid): one heat map each, the first key (in the sweep's
// order) along the rows, the value the run's task performance (m); cells
// that are not ok show their status. "" when there is none.
std::string SweepHeatMaps(store::Store& store);

}  // namespace jumpsweep::report
