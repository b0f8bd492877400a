// The `validation` table (engine/result/validation_rows.h): a validated
// run's rows, one per scenario, written and read back.
#pragma once

#include <string>
#include <vector>

#include "engine/result/validation_rows.h"
#include "engine/store/store.h"

namespace jumpsweep::store {

// The validation table's status text of a row: "ok" (the replay reached
// t_f) or "failed".
const char* ValidationStatusName(bool ok);
bool IsValidationOk(const std::string& status_text);

class Validations {
 public:
  explicit Validations(Store& store) : store_(store) {}

  // Replaces the run's validation rows in one transaction (created_at the
  // wall clock, Unix s).
  void Write(const RunValidation& v, const std::string& engine_version,
             const std::string& git_commit);
  // The run's validation rows as stored (empty: never validated);
  // *source_performance_m, when given and there are rows, the run's value
  // they were judged against (m; NaN when NULL).
  std::vector<ValidationRow> Read(const std::string& key,
                                  double* source_performance_m = nullptr) const;

 private:
  Store& store_;
};

}  // namespace jumpsweep::store
