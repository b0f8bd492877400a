// RunSpec: one fully resolved run (DESIGN.md "Run keys"). Run keys are a
// flat JSON object with dotted names ("spring.stiffness": 10000); every key
// is checked against the table in run_spec.cpp, and missing keys take their
// documented defaults. The canonical JSON of a RunSpec (all keys, sorted)
// plus kModelVersion hashes to the run key.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/model/robot_model.h"
#include "engine/sim/sim_settings.h"

namespace jumpsweep {

// Bump when a change alters stored results: it is part of every run key.
inline constexpr const char* kModelVersion = "2";

enum class Task { kVertical, kBroad };

// What the velocity-limit residuals bound (MODEL.md §6): the sampled joint
// velocities qdot_j(t_k), which is what §7 judges (default), or the control
// points of the derivative spline, the paper's conservative form.
enum class VelocityOn { kSamples, kControlPoints };

struct Weights {
  double performance = 1.0;  // on (J_target - J_perf), 1/m
  double torque = 1.0;       // on each torque-limit excess, 1/(N m)
  double velocity = 1.0;     // on each velocity-limit excess (samples or control points), s/rad
  double posture = 10.0;     // on alpha_trunk(t_f), 1/rad
  double rate = 1.0;         // on alphadot_trunk(t_f), s/rad
  double drift = 1.0;        // vertical: on x_com(t_f) - x_com(0), 1/m
  double height = 10.0;      // broad: on max(0, 0.85 z_stand - z_com(t_f)), 1/m
};

struct SolverSettings {
  int max_iterations = 100;
  double function_tolerance = 1e-6;
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-8;
  int continuation_stages = 2;  // penalty continuation stages (1: none)
};

// The global stage (engine/search/): restarted CMA-ES on the double
// simulation, ranked feasibility first, then the LM polish of its best
// distinct candidates.
struct SearchSettings {
  int evaluations = 40000;   // simulations of the global stage (0: none)
  double sigma0 = 0.5;       // initial CMA-ES step size, rad
  int popsize = 24;          // first restart's population (0: 4 + floor(3 ln n) = 12)
  int polish = 4;            // distinct CMA-ES candidates refined by LM
  double penalty = 3;        // m of fitness per unit of graded violation (0: feasibility first)
};

struct RunSpec {
  Task task = Task::kVertical;
  Variant robot = Variant::kBiarticular;
  SpringParams spring;               // activation angle in rad
  double activation_angle_deg = -90.0;  // as given, for the canonical JSON
  std::string masses_name = "paper";  // empty when explicit
  MassSet masses;
  SimSettings sim;                    // t_final, dt, friction, q_start, q_final, spline layout
  double torque_limit_Nm = 20.0;
  double velocity_limit_radps = 20.0;
  VelocityOn velocity_on = VelocityOn::kSamples;
  int jumps = 1;                      // feasible: exactly this many jumps (MODEL.md §7); -1: any
  double body_clearance_m = 0.0;      // feasible: non-contact body points at or above this height
  std::optional<std::vector<double>> free_points;  // 3 x num_free, joint-major, rad
  int starts = 3;                     // LM starts from the three initial guesses and perturbations
  int seed = 0;
  Weights weights;
  SolverSettings solver;
  SearchSettings search;

  RobotModel Model() const { return MakeRobotModel(masses, robot, spring); }
};

// One problem with user input: the key (or file location) and what is wrong.
struct SpecIssue {
  std::string key;
  std::string message;
};

// Bad user input. what() lists every issue, one per line.
class SpecError : public std::invalid_argument {
 public:
  explicit SpecError(std::vector<SpecIssue> issues);
  SpecError(const std::string& key, const std::string& message)
      : SpecError(std::vector<SpecIssue>{{key, message}}) {}
  const std::vector<SpecIssue>& issues() const { return issues_; }

 private:
  std::vector<SpecIssue> issues_;
};

// All valid key names.
const std::vector<std::string>& RunKeyNames();
// Levenshtein distance (insertions, deletions, substitutions).
size_t EditDistance(const std::string& a, const std::string& b);

// The valid key closest to `key` (edit distance), for "did you mean".
std::string ClosestRunKey(const std::string& key);

// Checks a flat object of run keys; `where` prefixes each issue's key
// (e.g. "table4.json: grid"). Empty result: valid.
std::vector<SpecIssue> CheckRunKeys(const nlohmann::json& keys, const std::string& where = "");

// Fills defaults, validates, builds the RunSpec. Throws SpecError.
RunSpec ResolveRunSpec(const nlohmann::json& keys);

// The fully resolved keys, canonical (sorted, all defaults explicit).
nlohmann::json CanonicalJson(const RunSpec& spec);

// Content hash: hex SHA-256 of CanonicalJson(spec).dump() + kModelVersion.
std::string RunKey(const RunSpec& spec);

// Parses "KEY=VALUE" from the command line into keys[KEY]. VALUE is read as
// JSON when it parses (numbers, arrays, true/false), else as a string.
void ApplySetArgument(const std::string& arg, nlohmann::json* keys);

const char* TaskName(Task t);

}  // namespace jumpsweep
