// Co-design optima in the HTML report: a co-design run (its spec's `design`
// names free keys, engine/spec/design.h) stores its winning design in
// results.design_json; the run page's summary card shows it, and the index
// marks it on the heat map of a fixed-design landscape over the same keys
// (html_heat_map.h).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/report/lookup.h"
#include "engine/store/report_reads.h"

namespace jumpsweep::report {

struct CodesignOptimum {
  std::string key;        // the run key
  nlohmann::json spec;    // its canonical spec
  nlohmann::json design;  // results.design_json: {design key: value in its unit}
  double value_m = 0;     // performance_m, m
};

// The ok co-design runs of `runs` with a stored design, in `runs`' order.
std::vector<CodesignOptimum> CodesignOptima(const store::ReportReads& reads,
                                            const std::vector<RunRow>& runs);

// A design's values with units, e.g. "spring.stiffness 12000 N/m,
// spring.activation_angle_deg -87.5 deg" (Short: 6 significant digits), escaped;
// "" for anything but a JSON object.
std::string DesignHtml(const nlohmann::json& design);

}  // namespace jumpsweep::report
