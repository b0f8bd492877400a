#include "engine/report/paper_values.h"

namespace jumpsweep::report {

std::optional<double> PaperValues::At(const std::vector<std::string>& path) const {
  const nlohmann::json* j = &values_;
  for (const auto& p : path) {
    if (!j->is_object() || !j->contains(p)) return std::nullopt;
    j = &(*j)[p];
  }
  if (!j->is_number()) return std::nullopt;
  return j->get<double>();
}

}  // namespace jumpsweep::report
