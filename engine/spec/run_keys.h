// The run keys (docs/run-keys.md): one definition per key, giving its name,
// type, admissible range, unit, meaning, and how it reads from and writes to
// a RunSpec. Everything else is derived from these definitions:
//   - the defaults are the RunSpec struct's member initializers, read back
//     through each key's getter (one source of truth for a default);
//   - validation (CheckRunKeys) uses the type, range and choices;
//   - ResolveRunSpec applies each key's setter in table order;
//   - CanonicalJson writes each key's getter;
//   - `jumpsweep keys` prints the table, and docs/run-keys.md's table is checked
//     against it.
#pragma once

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/spec/spec_error.h"

namespace jumpsweep {

struct RunSpec;

enum class KeyType {
  kNumber,      // a finite double within [min, max] (min exclusive if so marked)
  kInteger,     // an integer within [min, max]
  kChoice,      // one of `choices`
  kJoints,      // [hip, knee, ankle] within the joint limits, rad
  kPerJoint,    // a number for every joint, or [hip, knee, ankle], each within [min, max]
  kFreePoints,  // null, or 3 x spline.free numbers within the joint limits, rad
  kMasses,      // a mass-set name or {trunk, thigh, calf, foot} in kg
  kDesign,      // {design key: [lo, hi]} (engine/spec/design.h)
  kScenarios,   // a list of robustness scenario names (engine/spec/robust.h)
};

// What a key is to the runs that share motions. The joints are prescribed,
// so a motion does not depend on the spring: two runs whose motion-group
// keys are equal can replay each other's winners (cross-seeding, stored
// motions; crossseed/cross_seed.h's GroupKey).
enum class KeyRole {
  kMotion,  // the motion and its judge: task, masses, timing, leg, limits, spline layout
  kCell,    // what sets a cell apart among runs sharing motions: robot, spring.*, design, robust
  kSearch,  // how the run searches: starts, search.*, solver.*, weights.*, a given start
  kSeed,    // the seed of its random choices
};

struct RunKeyDef {
  std::string name;
  KeyType type = KeyType::kNumber;
  std::string unit;  // "" when dimensionless or a choice
  std::string doc;   // one line: what the key means
  double min = -INFINITY, max = INFINITY;
  bool min_exclusive = false;
  std::vector<std::string> choices;
  // The default: getter(RunSpec{}), except for keys whose default depends on
  // another key, where it is null and `default_doc` says how it is chosen.
  nlohmann::json default_value;
  std::string default_doc;
  // Left out of the canonical JSON while at its default, so that a key added
  // later, off by default, leaves every earlier run key unchanged.
  bool omit_when_default = false;
  KeyRole role = KeyRole::kMotion;
  // The key's value in a resolved RunSpec (canonical: what the run key hashes).
  std::function<nlohmann::json(const RunSpec&)> get;
  // Writes an already validated value. Setters run in table order, so a
  // setter may read keys defined above it (t_final reads task).
  std::function<void(const nlohmann::json&, RunSpec*)> set;
};

// Every key, in application order.
const std::vector<RunKeyDef>& RunKeyDefs();
// "motion", "cell", "search", "seed".
const char* KeyRoleName(KeyRole role);

// nullptr when `name` is not a run key.
const RunKeyDef* FindRunKey(const std::string& name);
// All valid key names, in table order.
const std::vector<std::string>& RunKeyNames();

// Levenshtein distance (insertions, deletions, substitutions).
size_t EditDistance(const std::string& a, const std::string& b);
// The valid key closest to `key` (edit distance), for "did you mean".
std::string ClosestRunKey(const std::string& key);

// Checks a flat object of run keys, each on its own (ResolveRunSpec adds the
// checks across keys); `where` prefixes each issue's key (e.g.
// "table4.json: grid"). Empty result: valid.
std::vector<SpecIssue> CheckRunKeys(const nlohmann::json& keys, const std::string& where = "");

// The key table as Markdown (| key | type | default | unit | meaning |), the
// table of docs/run-keys.md.
std::string RunKeysMarkdown();
// The key table as JSON: [{name, type, default, unit, min, max, choices, doc}].
nlohmann::json RunKeysJson();

}  // namespace jumpsweep
