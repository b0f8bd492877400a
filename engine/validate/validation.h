// Validation of a stored optimum (docs/validation.md): its motion
// re-simulated at h, h/2, h/4, under the model's uncertain parameters, and
// replayed in MuJoCo with torque-limited and with unlimited servos; rows of
// the `validation` table (schema/003_validation.sql, 010_mujoco_limited.sql).
#pragma once

#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/spec/run_spec.h"
#include "engine/result/validation_rows.h"
#include "engine/validate/mujoco_replay.h"
#include "engine/validate/replay_verdict.h"
#include "engine/validate/resimulate.h"

namespace jumpsweep::validate {

// The rows' plain data (ReplayColumns, ValidationRow, RunValidation,
// StoredRun) is engine/result/validation_rows.h; the store reads and writes it.
using jumpsweep::kMujocoLimited;
using jumpsweep::kMujocoUnlimited;
using jumpsweep::ReplayColumns;
using jumpsweep::RunValidation;
using jumpsweep::StoredRun;
using jumpsweep::ValidationRow;

struct ValidateOptions {
  std::vector<int> divisors = FullLadder();  // time steps h / d
  bool robustness = true;
  bool mujoco = true;
  RobustnessSettings robust;
  MujocoSettings mujoco_settings;      // both replays (torque_limited is set per replay)
  VerdictSettings verdict;
};

// The engine's value a MuJoCo replay is judged against (one function, so
// that the rule can change in one place): the run's stored value, which
// under model version 3 is step-converged (MODEL.md §7: feasible on the
// ladder h..h/8, drift <= 1 %); for a robust run, whose value is its worst
// case over scenarios while the replay simulates the nominal model, the
// stored nominal value.
double ComparisonValue(const StoredRun& run);

// Validates the run's stored motion.
RunValidation ValidateMotion(const StoredRun& run, const ValidateOptions& options = {});

// The store reads the motion and writes and reads the rows:
// store::LoadStoredRun (engine/store/stored_run.h), store::Validations
// (engine/store/validations.h).

}  // namespace jumpsweep::validate
