// Shared pieces of the command-line front end.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/run/versions.h"

namespace jumpsweep::cli {

// Exit codes (README "Exit codes").
constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitRunsFailed = 3;
constexpr int kExitDbError = 4;  // the database failed (I/O, disk full, read-only, corrupt, locked)
constexpr int kExitUnfinished = 5;  // run: runs (or cross-seeding) left held by other processes
constexpr int kExitInterrupted = 130;

// Bad command-line input that is not a run-key problem; exit code 2.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// --set KEY=VALUE ... into a flat object of run keys (values read as JSON
// when they parse). Throws SpecError.
nlohmann::json ParseSetArguments(const std::vector<std::string>& sets);

// The database path: --db, else $JUMPSWEEP_DB, else ./jumpsweep.db.
std::string DatabasePath(const std::string& flag_value);

using run::EngineVersion;  // engine/run/versions.h
using run::GitCommit;

}  // namespace jumpsweep::cli
