// Strict JSON reading for sweep files. nlohmann::json accepts duplicate keys
// and silently keeps the last one; a sweep file with "spring.stiffness" twice
// in `base` is almost certainly a mistake, so this reader reports every
// duplicate key with its location (e.g. "base.masses", "cases[1]"). Object
// keys keep their file order (ordered_json), which fixes the grid's axis order.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/spec/run_spec.h"

namespace jumpsweep {

// Parses `text`. `where` (usually the file path) prefixes every issue's key.
// Duplicate keys are appended to `issues` and parsing continues; a syntax
// error (including NaN/Infinity, which are not JSON) is appended with
// nlohmann's line/column and nullopt is returned; so is a number that
// overflows a double (1e999).
std::optional<nlohmann::ordered_json> ParseStrictJson(const std::string& text,
                                                      const std::string& where,
                                                      std::vector<SpecIssue>* issues);

// A key as messages echo it: whole up to 64 characters, else its first 64
// and its length (a 10 MB key is neither printed nor compared whole).
std::string EchoKey(const std::string& key);
constexpr size_t kMaxKeyEcho = 64;

// "where: location", or just "where" at the top level.
std::string JoinLocation(const std::string& where, const std::string& location);

}  // namespace jumpsweep
