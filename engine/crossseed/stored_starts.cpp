#include "engine/crossseed/stored_starts.h"

#include <algorithm>

#include "engine/crossseed/cross_seed.h"

namespace jumpsweep::crossseed {

StoredMotions::StoredMotions(const std::vector<store::StoredWinner>& winners) {
  for (const store::StoredWinner& w : winners) {
    // The store validates what it reads; a spec that does not parse here is
    // simply of no group.
    const nlohmann::json spec = nlohmann::json::parse(w.spec_json, nullptr, false);
    if (spec.is_discarded() || !spec.is_object()) continue;
    by_group_[GroupKey(spec)].push_back(w);
  }
  for (auto& [group, ws] : by_group_) {
    std::stable_sort(ws.begin(), ws.end(), [](const store::StoredWinner& a, const store::StoredWinner& b) {
      return a.performance != b.performance ? a.performance > b.performance : a.key < b.key;
    });
  }
}

std::vector<StoredStart> StoredMotions::For(const nlohmann::json& canonical, const std::string& self_key,
                                            const std::set<std::string>& exclude) const {
  std::vector<StoredStart> out;
  const auto it = by_group_.find(GroupKey(canonical));
  if (it == by_group_.end()) return out;
  for (const store::StoredWinner& w : it->second) {
    if (static_cast<int>(out.size()) >= kMaxStoredStarts) break;
    if (w.key == self_key || exclude.count(w.key)) continue;
    const bool seen = std::any_of(out.begin(), out.end(),
                                  [&](const StoredStart& s) { return s.free_points == w.free_points; });
    if (!seen) out.push_back({w.key, w.free_points});
  }
  return out;
}

}  // namespace jumpsweep::crossseed
