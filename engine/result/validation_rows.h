// Validation of a stored optimum as plain data (docs/validation.md): the
// rows of the `validation` table (schema/003_validation.sql,
// 010_mujoco_limited.sql) that engine/validate/ computes, the store writes
// and reads, and the report shows; and the stored run they start from.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/result/enum_names.h"
#include "engine/spec/run_spec.h"

namespace jumpsweep {

// The MuJoCo rows' own columns (schema/010_mujoco_limited.sql).
struct ReplayColumns {
  std::optional<double> servo_torque_limit_Nm;  // nullopt: unlimited servos
  double comparison_performance_m = 0;          // ComparisonValue of the run, m
  double performance_gap = 0;                   // performance / comparison - 1
  std::array<double, 3> at_limit_s{};           // hip, knee, ankle
  std::array<double, 3> tracking_error_deg{};
  std::array<double, 2> peak_normal_N{}, peak_tangential_N{}, slip_mm{};  // heel, toe
  double final_trunk_angle_deg = 0;
  int flights = 0, jumps = 0, unweightings = 0, touchdowns = 0;
  double timestep_s = 0, step_change_m = NAN;
  std::optional<bool> performed;                // the verdict: the limited row only
  std::string verdict;
};

// What a validation row re-simulates: the run at another time step (and
// the ladder), under a perturbed model parameter, or in MuJoCo. Its text
// ("step", "robust", "mujoco") is the validation table's `kind`.
enum class ValidationKind { kStep, kRobust, kMujoco };

inline const char* ValidationKindName(ValidationKind k) {
  switch (k) {
    case ValidationKind::kStep: return "step";
    case ValidationKind::kRobust: return "robust";
    case ValidationKind::kMujoco: return "mujoco";
  }
  return "unknown";
}

inline constexpr ValidationKind kAllValidationKinds[] = {ValidationKind::kStep, ValidationKind::kRobust,
                                                         ValidationKind::kMujoco};

// nullopt for text that names no kind.
inline std::optional<ValidationKind> ParseValidationKind(const std::string& text) {
  return ParseName(text, kAllValidationKinds, ValidationKindName);
}

// One row of the validation table.
struct ValidationRow {
  std::string scenario;
  ValidationKind kind = ValidationKind::kStep;
  double dt_s = 0;
  bool ok = false;                 // reached t_f
  std::string error;
  double performance_m = 0, jump_height_m = 0;
  double takeoff_time_s = -1;      // -1: no jump
  std::optional<bool> feasible;    // §7 (nullopt for mujoco)
  std::vector<std::string> violations;
  nlohmann::json details = nlohmann::json::object();
  std::optional<ReplayColumns> replay;  // kind mujoco
};

// The MuJoCo rows' scenarios: servos force-limited at the motor's range,
// and unlimited (the only MuJoCo row of databases before schema 10).
inline constexpr const char* kMujocoLimited = "mujoco-limited";
inline constexpr const char* kMujocoUnlimited = "mujoco";

// A run's validation.
struct RunValidation {
  std::string key;
  double source_performance_m = 0;  // the stored value
  double comparison_performance_m = 0;  // the value the replays are judged against
  std::vector<ValidationRow> rows;  // step rows, then robust rows, then mujoco-limited, mujoco
};

// A stored run: its spec and its winner's free points, from the database.
struct StoredRun {
  std::string key, status;
  RunSpec spec;
  std::vector<double> free_points;
  double performance_m = 0;                     // results.performance_m: the run's value
  std::optional<double> nominal_performance_m;  // robust runs: the nominal model's J_perf
};

}  // namespace jumpsweep
