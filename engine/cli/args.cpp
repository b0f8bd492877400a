#include "engine/cli/args.h"

#include <cstdlib>

#include "engine/cli/git_commit.h"  // generated at build time (engine/cli/git_commit.cmake)
#include "engine/spec/run_spec.h"

#ifndef JUMPSWEEP_VERSION
#define JUMPSWEEP_VERSION "0.0.0"
#endif

namespace jumpsweep::cli {

nlohmann::json ParseSetArguments(const std::vector<std::string>& sets) {
  nlohmann::json keys = nlohmann::json::object();
  for (const auto& s : sets) ApplySetArgument(s, &keys);
  return keys;
}

std::string DatabasePath(const std::string& flag_value) {
  if (!flag_value.empty()) return flag_value;
  if (const char* env = std::getenv("JUMPSWEEP_DB"); env && *env) return env;
  return "jumpsweep.db";
}

std::string GitCommit() { return JUMPSWEEP_GIT_COMMIT; }

std::string EngineVersion() {
  return std::string(JUMPSWEEP_VERSION) + " (model " + kModelVersion + ", commit " +
         JUMPSWEEP_GIT_COMMIT + ")";
}

}  // namespace jumpsweep::cli
