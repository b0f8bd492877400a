#include "engine/cli/args.h"

#include <cstdlib>

#include "engine/spec/run_spec.h"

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

}  // namespace jumpsweep::cli
