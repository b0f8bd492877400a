// `jumpsweep query` (runs and their results filtered, sorted, in chosen
// columns) and the lookups of runs and sweeps by name or key prefix.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/store/store.h"

namespace jumpsweep::store {

class Queries {
 public:
  explicit Queries(const Store& store) : store_(store) {}

  // Runs (optionally of one sweep, in sweep order) left-joined with their
  // results. `where`: "COLUMN OP VALUE" filters, ANDed; OP is one of
  // = != < <= > >= ~ (LIKE). VALUE is always bound as a parameter: a number
  // if it parses as one, else text (matching quotes around it are removed).
  // Columns (also in `columns` and `order_by`, "-col" = descending) are
  // those of v_results plus `key`, or any run key name such as
  // `spring.r_knee` (read from the spec JSON). Empty `columns`: a default
  // set. limit < 0: all rows. Throws QueryError for bad input.
  Table Query(const std::string& sweep, const std::vector<std::string>& where,
              const std::vector<std::string>& columns = {}, const std::string& order_by = "",
              int64_t limit = -1) const;
  // The column names Query accepts besides run key names, sorted.
  std::vector<std::string> QueryColumns() const;

  // The full key for a unique prefix (>= 1 hex digit). Throws QueryError
  // when none or several runs match.
  std::string ResolveKey(const std::string& prefix) const;
  // The run's canonical spec JSON text; nullopt when there is no such run.
  std::optional<std::string> SpecJson(const std::string& key) const;
  // Every sweep's name, sorted.
  std::vector<std::string> SweepNames() const;
  // The sweep's run keys by position. Throws QueryError for an unknown sweep.
  std::vector<std::string> SweepKeys(const std::string& sweep) const;

 private:
  const Store& store_;
};

}  // namespace jumpsweep::store
