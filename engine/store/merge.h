// `jumpsweep merge OUT IN...`: shard databases (of one schema version)
// into one.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/store/sqlite.h"

namespace jumpsweep::store {

// What a merge did, in rows of OUT.
struct MergeReport {
  int64_t sweeps_added = 0;
  int64_t memberships_added = 0;
  int64_t runs_copied = 0;     // finished runs copied (new, or replacing pending/running/failed)
  int64_t runs_pending = 0;    // unfinished input runs added as pending
  int64_t runs_unchanged = 0;  // finished in both with identical results
};

// Merge refused: the same run key has a different own search (its pass-0
// starts rows) in OUT and an input.
class MergeConflictError : public DbError {
 public:
  MergeConflictError(const std::string& message, std::vector<std::string> keys)
      : DbError(message), keys_(std::move(keys)) {}
  const std::vector<std::string>& keys() const { return keys_; }  // the conflicting run keys

 private:
  std::vector<std::string> keys_;
};

// In one transaction on OUT (created if missing): unions sweeps and
// membership and copies each input's finished runs that OUT lacks or has
// pending/running/failed. A run finished in both must have the same own
// search (its pass-0 starts rows, all columns but the wall time, compared
// exactly, NULL-safe); then the better value (cross-seeding may have
// improved either copy) is kept. A different own search is a conflict:
// nothing is written (a new OUT is removed) and MergeConflictError lists
// the keys. Inputs must be regular files with this binary's schema
// version (else DbInputError). Idempotent.
MergeReport Merge(const std::string& out_path, const std::vector<std::string>& in_paths);

}  // namespace jumpsweep::store
