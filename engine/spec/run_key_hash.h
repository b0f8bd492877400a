// The hash behind a run key (run_spec.h's RunKey), on the canonical JSON
// text itself: a stored run's key can be checked against its stored spec
// (engine/store/stored_input.h) under this or an earlier model version.
#pragma once

#include <string>

namespace jumpsweep {

// Hex SHA-256 of canonical_json + "\nmodel " + model_version.
std::string RunKeyOfText(const std::string& canonical_json, const std::string& model_version);

}  // namespace jumpsweep
