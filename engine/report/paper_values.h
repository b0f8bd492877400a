// The paper's reference values, the "paper" half of every cell: the numbers
// printed in its Tables III-VIII. They are data, kept in one place,
// reports/paper_values.json, keyed by table and then by the table's own row
// and column labels, e.g. {"table4", "-70", "5000"} (theta0 = -70 deg,
// k = 5000 N/m) -> 0.0758 (jump height, m).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace jumpsweep::report {

class PaperValues {
 public:
  explicit PaperValues(nlohmann::json values) : values_(std::move(values)) {}

  // The number at `path`, or nullopt if the paper gives none there.
  std::optional<double> At(const std::vector<std::string>& path) const;

 private:
  nlohmann::json values_;
};

}  // namespace jumpsweep::report
