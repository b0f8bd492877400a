// The stored motions a run starts from (MODEL.md §8, "Stored motions").
//
// The joints are prescribed, so the winner of any run of the same group
// (GroupKey: same task, masses, timing, limits and spline layout) is a
// motion this run can replay and judge by its own rules. A run started with
// a database offers its search the winners of that database's ok runs of
// its group: best stored value first (ties by run key), each motion once,
// at most kMaxStoredStarts, never its own and never those of `exclude` (a
// sweep's own runs, which cross-seeding replays once they are all done).
// The lists are a function of the database's content when it was read.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "engine/pipeline/optimize.h"
#include "engine/store/results.h"

namespace jumpsweep::crossseed {

inline constexpr int kMaxStoredStarts = 16;

class StoredMotions {
 public:
  // The winners by group, each stored spec parsed once (a sweep asks for
  // every one of its runs).
  explicit StoredMotions(const std::vector<store::StoredWinner>& winners);

  // The starts of the run with canonical keys `canonical` (CanonicalJson)
  // and run key `self_key`.
  std::vector<StoredStart> For(const nlohmann::json& canonical, const std::string& self_key,
                               const std::set<std::string>& exclude = {}) const;

 private:
  std::map<std::string, std::vector<store::StoredWinner>> by_group_;  // best first, ties by key
};

}  // namespace jumpsweep::crossseed
