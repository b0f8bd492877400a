#include "engine/crossseed/stored_starts.h"

#include <algorithm>

#include "engine/crossseed/cross_seed.h"

namespace jumpsweep::crossseed {

std::vector<StoredStart> StoredStartsFor(const std::vector<store::StoredWinner>& winners,
                                         const nlohmann::json& canonical, const std::string& self_key,
                                         const std::set<std::string>& exclude) {
  const std::string group = GroupKey(canonical);
  std::vector<const store::StoredWinner*> same;
  for (const store::StoredWinner& w : winners) {
    if (w.key == self_key || exclude.count(w.key)) continue;
    // The store validates what it reads; a spec that does not parse here is
    // simply not of this group.
    const nlohmann::json spec = nlohmann::json::parse(w.spec_json, nullptr, false);
    if (spec.is_discarded() || !spec.is_object() || GroupKey(spec) != group) continue;
    same.push_back(&w);
  }
  std::stable_sort(same.begin(), same.end(), [](const store::StoredWinner* a, const store::StoredWinner* b) {
    return a->performance != b->performance ? a->performance > b->performance : a->key < b->key;
  });
  std::vector<StoredStart> out;
  for (const store::StoredWinner* w : same) {
    if (static_cast<int>(out.size()) >= kMaxStoredStarts) break;
    const bool seen = std::any_of(out.begin(), out.end(),
                                  [&](const StoredStart& s) { return s.free_points == w->free_points; });
    if (!seen) out.push_back({w->key, w->free_points});
  }
  return out;
}

}  // namespace jumpsweep::crossseed
