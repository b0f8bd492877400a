// Where a row of a run's search came from, as a type. Its text ("global",
// "local", ...) is what the store's starts.origin and results.best_origin
// hold and `optimize --json` prints: OriginName writes it, ParseStartOrigin
// reads it back.
#pragma once

#include <optional>
#include <string>

#include "engine/result/enum_names.h"

namespace jumpsweep {

enum class StartOrigin {
  kGlobal,     // a CMA-ES restart of the global stage
  kLocal,      // an LM start from an initial guess
  kPolish,     // LM from a global candidate
  kStored,     // a stored winner of a compatible run, replayed or polished
  kCrossSeed,  // another run of the sweep's winner, replayed or polished
  kRescue,     // CMA-ES from the global best, ranked by the final judge
};

inline constexpr StartOrigin kAllStartOrigins[] = {StartOrigin::kGlobal, StartOrigin::kLocal,
                                                   StartOrigin::kPolish, StartOrigin::kStored,
                                                   StartOrigin::kCrossSeed, StartOrigin::kRescue};

inline const char* OriginName(StartOrigin o) {
  switch (o) {
    case StartOrigin::kGlobal: return "global";
    case StartOrigin::kLocal: return "local";
    case StartOrigin::kPolish: return "polish";
    case StartOrigin::kStored: return "stored";
    case StartOrigin::kCrossSeed: return "cross-seed";
    case StartOrigin::kRescue: return "rescue";
  }
  return "unknown";
}

// nullopt for text that names no origin.
inline std::optional<StartOrigin> ParseStartOrigin(const std::string& text) {
  return ParseName(text, kAllStartOrigins, OriginName);
}

}  // namespace jumpsweep
