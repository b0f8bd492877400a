#include "engine/store/stored_input.h"

#include "engine/spec/run_key_hash.h"
#include "engine/spec/run_spec.h"
#include "engine/store/sqlite.h"
#include "engine/sweep/strict_json.h"

namespace jumpsweep::store {

RunStatus StatusOf(const std::string& text) {
  if (const std::optional<RunStatus> s = ParseRunStatus(text)) return *s;
  throw DbError("the database holds an unknown run status '" + text + "'");
}

namespace {

// As for sweep files (engine/sweep/sweep.cpp): no stored value comes near.
constexpr size_t kMaxStoredJsonBytes = size_t{16} << 20;

// The model versions a stored key may be hashed with (run_spec.h's
// kModelVersion is 3 as this is written).
constexpr int kMaxModelVersion = 99;

// nullopt (with the reason) unless `text` is strict JSON within the limits.
std::optional<nlohmann::json> TryParse(const std::string& text, std::string* reason) {
  if (text.empty()) return nlohmann::json();
  if (text.size() > kMaxStoredJsonBytes) {
    *reason = "larger than 16 MiB (" + std::to_string(text.size()) + " bytes)";
    return std::nullopt;
  }
  std::vector<SpecIssue> issues;
  std::optional<nlohmann::ordered_json> j = ParseStrictJson(text, "", &issues);
  if (!issues.empty()) {
    *reason = EchoKey(issues.front().message);
    return std::nullopt;
  }
  return nlohmann::json(*j);  // at most 64 levels: this copy's recursion is bounded
}

}  // namespace

bool IsRunKey(const std::string& key) {
  if (key.size() != kRunKeyLength) return false;
  for (char c : key) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

const std::string& CheckedRunKey(const std::string& key) {
  if (!IsRunKey(key)) {
    throw DbError("the database holds a malformed run key '" + EchoKey(key) + "' (not " +
                  std::to_string(kRunKeyLength) + " lowercase hex digits): damaged or crafted");
  }
  return key;
}

bool KeyMatchesSpec(const std::string& key, const std::string& spec_json) {
  if (RunKeyOfText(spec_json, kModelVersion) == key) return true;
  // A database keeps the runs of earlier models, and a shard may come from
  // a newer binary of the same schema: any model version 1..kMaxModelVersion.
  // The key still has to be the hash of the row's own spec.
  for (int v = 1; v <= kMaxModelVersion; ++v) {
    if (RunKeyOfText(spec_json, std::to_string(v)) == key) return true;
  }
  return false;
}

nlohmann::json ParseStoredJson(const std::string& text, const std::string& what) {
  std::string reason;
  std::optional<nlohmann::json> j = TryParse(text, &reason);
  if (!j) throw DbError(what + " in the database is not valid JSON: " + reason);
  return std::move(*j);
}

nlohmann::json ParseStoredJsonOrDiscarded(const std::string& text) {
  std::string reason;
  std::optional<nlohmann::json> j = TryParse(text, &reason);
  return j ? std::move(*j) : nlohmann::json(nlohmann::json::value_t::discarded);
}

std::vector<double> WinnerPoints(const std::string& text) {
  if (text.empty()) return {};
  const nlohmann::json j = ParseStoredJson(text, "a cross-seeding winner's free_points_json");
  try {
    return j.get<std::vector<double>>();
  } catch (const nlohmann::json::exception&) {
    throw DbError("a cross-seeding winner's free_points_json in the database is not an array "
                  "of numbers");
  }
}

}  // namespace jumpsweep::store
