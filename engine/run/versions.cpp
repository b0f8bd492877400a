#include "engine/run/versions.h"

#include "engine/run/git_commit.h"  // generated at build time (engine/run/git_commit.cmake)
#include "engine/spec/run_spec.h"

#ifndef JUMPSWEEP_VERSION
#define JUMPSWEEP_VERSION "0.0.0"
#endif

namespace jumpsweep::run {

std::string GitCommit() { return JUMPSWEEP_GIT_COMMIT; }

std::string EngineVersion() {
  return std::string(JUMPSWEEP_VERSION) + " (model " + kModelVersion + ", commit " +
         JUMPSWEEP_GIT_COMMIT + ")";
}

}  // namespace jumpsweep::run
