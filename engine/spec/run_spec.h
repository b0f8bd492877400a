// RunSpec: one fully resolved run (docs/run-keys.md). Run keys are a flat
// JSON object with dotted names ("spring.stiffness": 10000); each key is
// defined once, in run_keys.cpp, and missing keys take their defaults, which
// are this struct's member initializers. The canonical JSON of a RunSpec (all
// keys, sorted) plus kModelVersion hashes to the run key.
//
// Layering: the spec sits above the simulation. It composes the plain-data
// settings of every layer (SpringParams, SimSettings, FeasibilityLimits,
// Weights, SolverSettings, SearchSettings), each declared in a header of its
// own layer that holds no code. The components take their own settings (the
// simulation SimSettings, Summarize FeasibilityLimits, JumpCost
// JumpCostParams; SolveLm SolverSettings; GlobalSearch SearchSettings); only
// the run-level entry points (engine/pipeline/: Optimize, Judge, ScoreContext;
// the store) take a RunSpec.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/model/robot_model.h"
#include "engine/model/task.h"
#include "engine/spec/cost_settings.h"
#include "engine/spec/search_settings.h"
#include "engine/sim/sim_settings.h"
#include "engine/sim/summary.h"
#include "engine/spec/run_keys.h"
#include "engine/spec/spec_error.h"

namespace jumpsweep {

// Bump when a change alters stored results: it is part of every run key.
// 4: the final judge of a row is h .. h/64 and its drift the spread of J.
// 5: the state at which a heel or toe leaves the ground is not an approach
//    (its downward speed counts as 0: MODEL.md §7).
inline constexpr const char* kModelVersion = "5";

// A design key freed within [lo, hi] (engine/spec/design.h).
struct DesignBound {
  std::string key;
  double lo = 0, hi = 0;
};

struct RunSpec {
  Task task = Task::kVertical;
  Variant robot = Variant::kBiarticular;
  SpringParams spring;               // activation angle in rad
  double activation_angle_deg = -90.0;  // as given, for the canonical JSON
  std::string masses_name = "paper";  // empty when explicit
  MassSet masses;
  SimSettings sim;                    // t_final, dt, friction, q_start, q_final, spline layout
  LegGeometry leg;                    // link lengths, foot, inertia rule (leg.* keys; Table I by default)
  // leg.start: "given" keeps q_start; "stable-squat" replaces its hip angle by
  // the one that puts the COM where Table I's squat has it along the foot
  // (SquatFootFraction).
  bool stable_squat = false;
  // The §7 rules (engine/sim/summary.h), as the limits.* keys set them: the
  // joint motors (engine/motor/motor.h: the torque bound's model, the stall
  // torque tau_s, no-load speed and peak power), the velocity limit, the
  // jump count, body clearance, approach speed and zone, the step drift;
  // `broad` follows `task`.
  FeasibilityLimits limits;
  std::array<double, 3> rotor_inertia_kgm2{};  // reflected rotor inertia per joint, kg m^2
  VelocityOn velocity_on = VelocityOn::kSpline;
  std::optional<std::vector<double>> free_points;  // 3 x num_free, joint-major, rad
  int starts = 3;                     // LM starts from the three initial guesses and perturbations
  int seed = 0;
  Weights weights;
  SolverSettings solver;
  SearchSettings search;
  std::vector<DesignBound> design;    // co-design: keys optimized with the motion (empty: none)
  // Robust objective (engine/spec/robust.h): scenario names, sorted; the
  // run's value is its worst case over them and the nominal model. Empty: none.
  std::vector<std::string> robust;

  RobotModel Model() const {
    RobotModel m = MakeRobotModel(masses, robot, spring, leg);
    m.rotor_inertia_kgm2 = rotor_inertia_kgm2;
    return m;
  }
};

// Fills defaults, validates, builds the RunSpec. Throws SpecError.
RunSpec ResolveRunSpec(const nlohmann::json& keys);

// The fully resolved keys, canonical (sorted, all defaults explicit).
nlohmann::json CanonicalJson(const RunSpec& spec);

// Content hash: hex SHA-256 of CanonicalJson(spec).dump() + kModelVersion.
std::string RunKey(const RunSpec& spec);

// Parses "KEY=VALUE" from the command line into keys[KEY]. VALUE is read as
// JSON when it parses (numbers, arrays, true/false), else as a string.
void ApplySetArgument(const std::string& arg, nlohmann::json* keys);

// Parses "KEY=LO:HI" (optimize --design) into keys["design"][KEY] = [LO, HI].
void ApplyDesignArgument(const std::string& arg, nlohmann::json* keys);

// leg.start = stable-squat's target: the fraction of the way from heel to
// toe at which Table I's squat (q_start's default, Table I's leg) has its
// COM (0.869); a leg's stable squat puts its COM there.
double SquatFootFraction();


}  // namespace jumpsweep
