// The summary card at the top of a run page: the value (the task's
// performance), feasibility and the violations, the peak torques against the
// limit, the spring, a co-design run's winning design (html_codesign.h) and
// the validation status. All from the stored result
// and spec; no physics here.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/store/store.h"

namespace jumpsweep::report {

// A results column of a `SELECT * FROM results` row by name (NULL when the
// table has no row or no such column).
store::Value ResultColumn(const store::Table& result, const std::string& name);

// The torque limit of each joint (hip, knee, ankle) from a canonical spec's
// limits.torque (one number or three), N m; 20 N m when absent.
std::array<double, 3> TorqueLimits(const nlohmann::json& spec);

// The results columns the card shows (full precision in its tooltips), in
// results order; the page's Result table shows the others.
const std::vector<std::string>& CardColumns();

// The card (a <section class="card">). `status`: the run's; `validation`:
// the validation status as HTML (already escaped). The value is in an
// element with class "card-value" and its full precision in data-value-m.
std::string RunSummaryCard(const nlohmann::json& spec, const store::Table& result,
                           const std::string& status, const std::string& validation);

}  // namespace jumpsweep::report
