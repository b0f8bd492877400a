// One run's multi-start optimization, optionally stored in (and started from
// the stored motions of) a database: what `jumpsweep optimize` does and the
// Python module's optimize() calls (docs/python.md).
#pragma once

#include <atomic>
#include <cstdint>
#include <ostream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/result/run_result.h"
#include "engine/spec/run_spec.h"

namespace jumpsweep::run {

// A stop was requested (SIGINT, or Ctrl-C in Python) before the run ended.
// Nothing was stored; a claimed database run is pending again.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

struct OptimizeOptions {
  int jobs = 0;            // threads, 0: all cores
  std::string db;          // "": none; else also store the run there (a run in no sweep)
  bool reuse = true;       // with db: start also from its compatible runs' winners
  const std::atomic<bool>* stop = nullptr;  // polled before each task; may be nullptr
  // Incremented after each task (one simulation of the global stage, one LM
  // solve or replay after it), for a progress display polling it.
  std::atomic<int64_t>* tasks_done = nullptr;
  std::ostream* log = nullptr;  // notes (stored motions used, a run already stored); nullptr: none
};

struct OptimizeOutput {
  std::string key;      // the run key
  RunResult result;
  bool stored = false;  // written to options.db
};

// Throws SpecError (bad design values), store::DbError, Interrupted.
OptimizeOutput OptimizeRun(const RunSpec& spec, const OptimizeOptions& options);

// `optimize --json`: RunResultToJson plus the run key.
nlohmann::json OptimizeJson(const RunSpec& spec, const OptimizeOutput& out);

}  // namespace jumpsweep::run
