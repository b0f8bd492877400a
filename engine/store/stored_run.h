// A stored run's motion for validate (on any connection, before a Store is
// opened), and the lookups of run keys on a connection.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/result/validation_rows.h"
#include "engine/store/sqlite.h"

namespace jumpsweep::store {

// Reads run `key` (any schema version with the runs and results tables, so
// a read-only connection can check input before anything is written).
// nullopt when it has no stored motion (pending, running, failed, or no
// free points); `why` then says which. A stored motion of the wrong shape
// (not JSON, not numbers, a spec that does not resolve, points that do not
// fit the spline) is damage: nullopt, `why` says so and *corrupt is set.
// A co-design run is read as the run of its winning design (its spec at
// the stored design values, design cleared).
std::optional<StoredRun> LoadStoredRun(const Database& db, const std::string& key, std::string* why,
                                       bool* corrupt = nullptr);

// Key lookups on a connection (any schema version with the runs table), the
// keys as stored (not checked: a damaged key is the caller's to report).
// The full key for a unique prefix; QueryError when none or several match.
std::string ResolveKeyIn(const Database& db, const std::string& prefix);
// The sweep's run keys by position; QueryError for an unknown sweep.
std::vector<std::string> SweepKeysIn(const Database& db, const std::string& sweep);
// Every run key, sorted.
std::vector<std::string> AllRunKeys(const Database& db);

}  // namespace jumpsweep::store
