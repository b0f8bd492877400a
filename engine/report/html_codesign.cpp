#include "engine/report/html_codesign.h"

#include "engine/report/format.h"
#include "engine/report/html_run_summary.h"
#include "engine/report/html_text.h"
#include "engine/result/status.h"
#include "engine/spec/design.h"
#include "engine/store/stored_input.h"

namespace jumpsweep::report {

using nlohmann::json;

std::vector<CodesignOptimum> CodesignOptima(const store::ReportReads& reads,
                                            const std::vector<RunRow>& runs) {
  std::vector<CodesignOptimum> out;
  for (const RunRow& r : runs) {
    const auto design = r.spec.find("design");
    if (r.status != RunStatus::kOk || !r.performance_m || design == r.spec.end() ||
        !design->is_object() || design->empty()) {
      continue;
    }
    const store::Value stored = ResultColumn(reads.ResultRecord(r.key), "design_json");
    if (std::holds_alternative<std::nullptr_t>(stored)) continue;
    const json values = store::ParseStoredJsonOrDiscarded(store::ValueToString(stored));
    if (values.is_object() && !values.empty()) out.push_back({r.key, r.spec, values, *r.performance_m});
  }
  return out;
}

std::string DesignHtml(const json& design) {
  if (!design.is_object()) return "";
  std::string out;
  for (const auto& [k, v] : design.items()) {
    out += (out.empty() ? "" : ", ") + HtmlEscape(k) + " " + (v.is_number() ? Short(v.get<double>()) : "?") +
           (DesignUnit(k).empty() ? "" : " " + DesignUnit(k));
  }
  return out;
}

}  // namespace jumpsweep::report
