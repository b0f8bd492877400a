// The status of a run (and of each row of its search) as a type. Text
// ("ok", "infeasible", ...) exists only at the store's and the CLI's
// boundaries: StatusName writes it, ParseRunStatus reads it back.
#pragma once

#include <optional>
#include <string>

#include "engine/result/enum_names.h"

namespace jumpsweep {

enum class RunStatus {
  kPending,     // in the store, not yet claimed
  kRunning,     // claimed by a worker (a lease)
  kOk,          // finished, with a motion feasible by MODEL.md §7
  kInfeasible,  // finished, no feasible motion found
  kFailed,      // finished by a numerical failure (its reason is kept)
};

inline constexpr RunStatus kAllRunStatuses[] = {RunStatus::kPending, RunStatus::kRunning,
                                                RunStatus::kOk, RunStatus::kInfeasible,
                                                RunStatus::kFailed};

inline const char* StatusName(RunStatus s) {
  switch (s) {
    case RunStatus::kPending: return "pending";
    case RunStatus::kRunning: return "running";
    case RunStatus::kOk: return "ok";
    case RunStatus::kInfeasible: return "infeasible";
    case RunStatus::kFailed: return "failed";
  }
  return "unknown";
}

// nullopt for text that names no status.
inline std::optional<RunStatus> ParseRunStatus(const std::string& text) {
  return ParseName(text, kAllRunStatuses, StatusName);
}

// A result is stored: ok, infeasible or failed.
inline bool IsFinished(RunStatus s) {
  return s == RunStatus::kOk || s == RunStatus::kInfeasible || s == RunStatus::kFailed;
}

}  // namespace jumpsweep
