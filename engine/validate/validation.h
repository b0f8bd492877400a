// Validation of a stored optimum (issue #12, README "Validation"): its
// motion re-simulated at h, h/2, h/4, under the model's uncertain
// parameters, and replayed in MuJoCo; rows of the `validation` table
// (schema/003_validation.sql).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/spec/run_spec.h"
#include "engine/store/store.h"
#include "engine/validate/mujoco_replay.h"
#include "engine/validate/resimulate.h"

namespace jumpsweep::validate {

// One row of the validation table.
struct ValidationRow {
  std::string scenario, kind;      // kind: step | robust | mujoco
  double dt_s = 0;
  bool ok = false;                 // reached t_f
  std::string error;
  double performance_m = 0, jump_height_m = 0;
  double takeoff_time_s = -1;      // -1: no jump
  std::optional<bool> feasible;    // §7 (nullopt for mujoco)
  std::vector<std::string> violations;
  nlohmann::json details = nlohmann::json::object();
};

struct ValidateOptions {
  std::vector<int> divisors = FullLadder();  // time steps h / d
  bool robustness = true;
  bool mujoco = true;
  RobustnessSettings robust;
  MujocoSettings mujoco_settings;
};

// A run's validation.
struct RunValidation {
  std::string key;
  double source_performance_m = 0;  // the stored value
  std::vector<ValidationRow> rows;  // step rows, then robust rows, then mujoco
};

// Validates the motion `free` of the run `spec` (stored value source_performance_m).
RunValidation ValidateMotion(const std::string& key, const RunSpec& spec,
                             const std::vector<double>& free, double source_performance_m,
                             const ValidateOptions& options = {});

// A stored run: its spec and its winner's free points, from the database.
struct StoredRun {
  std::string key, status;
  RunSpec spec;
  std::vector<double> free_points;
  double performance_m = 0;
};
// Reads run `key` (any schema version with the runs and results tables, so
// a read-only connection can check input before anything is written).
// nullopt when it has no stored motion (pending, running, failed, or no
// free points); `why` then says which.
std::optional<StoredRun> LoadStoredRun(const store::Database& db, const std::string& key,
                                       std::string* why);

// Replaces the run's validation rows in one transaction.
void WriteValidation(store::Store& store, const RunValidation& v, const std::string& engine_version,
                     const std::string& git_commit);

// The run's validation rows as stored (empty: never validated).
std::vector<ValidationRow> ReadValidation(const store::Store& store, const std::string& key,
                                          double* source_performance_m = nullptr);

}  // namespace jumpsweep::validate
