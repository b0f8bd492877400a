// What a database holds is input, like a sweep file: shard databases come
// from cluster nodes and from other people. Run keys are checked before
// they name a file, a link or a merged row, and JSON read from a database
// goes through the sweep files' strict reader (nesting depth and size
// limited, duplicate keys refused), so a crafted row can neither escape a
// folder nor overflow the stack of a recursive dump.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/result/status.h"

namespace jumpsweep::store {

// A runs.status value read from a database; DbError when it names no status
// (the CHECK constraint of schema/001 makes that a damaged file).
RunStatus StatusOf(const std::string& text);

// A run key as the engine writes it: 64 lowercase hex digits (SHA-256).
constexpr size_t kRunKeyLength = 64;
bool IsRunKey(const std::string& key);

// `key` unchanged when IsRunKey, else throws DbError (the database is
// damaged or crafted: exit 4) naming the key as messages echo it.
const std::string& CheckedRunKey(const std::string& key);

// True when `key` is the SHA-256 of the row's spec_json text and a model
// version (engine/spec/run_key_hash.h): this binary's, an earlier one (a
// database keeps the runs of older models) or a later one (a shard from a
// newer binary of the same schema), up to model version 99.
bool KeyMatchesSpec(const std::string& key, const std::string& spec_json);

// JSON stored in a database (spec_json, free_points_json, ...), read with
// the sweep files' limits: at most 64 levels deep and 16 MiB, no duplicate
// keys. Empty text (NULL) reads as null. Throws DbError naming `what`.
nlohmann::json ParseStoredJson(const std::string& text, const std::string& what);

// The same, returning a discarded value instead of throwing (for readers
// that show a damaged value as absent).
nlohmann::json ParseStoredJsonOrDiscarded(const std::string& text);

// A winner's stored free_points_json (of a results or cross_seed row) as
// numbers, rad; "" (NULL) reads as none. DbError when it is not an array
// of numbers.
std::vector<double> WinnerPoints(const std::string& text);

}  // namespace jumpsweep::store
