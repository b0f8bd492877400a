// Shared by the report's tests: a run as the store registers it, and a
// hand-made result of one status and value.
#pragma once

#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "engine/result/run_result.h"
#include "engine/spec/run_spec.h"

namespace jumpsweep::report_test {

// (run key, canonical spec JSON) of the run these keys resolve to.
inline std::pair<std::string, std::string> Run(const nlohmann::json& keys) {
  const RunSpec spec = ResolveRunSpec(keys);
  return {RunKey(spec), CanonicalJson(spec).dump()};
}

// A result of `status` whose value (jump height) is `value` m; a run that is
// not ok failed on its trunk angle.
inline RunResult Result(const std::string& status, double value, double wall_time_s = 1) {
  RunResult r;
  r.status = ParseRunStatus(status).value();
  r.error = status == "ok" ? "" : "trunk angle 12 deg > 10 deg";
  r.best_start = 0;
  r.summary.jump_height_m = value;
  r.summary.performance = value;
  r.wall_time_s = wall_time_s;
  return r;
}

}  // namespace jumpsweep::report_test
