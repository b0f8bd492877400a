// One run's page of the HTML report (runs/<key12>.html): its spec, result
// and feasibility, every row of its search with its origin, its time series
// plotted from the stored samples, and its validation rows.
#pragma once

#include <string>

#include "engine/store/store.h"

namespace jumpsweep::report {

// The page of run `key`, all from the database. Throws std::invalid_argument
// for a key not in the database.
std::string RenderRunPage(store::Store& store, const std::string& key);

}  // namespace jumpsweep::report
