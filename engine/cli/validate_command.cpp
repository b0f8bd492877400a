// jumpsweep validate: trust in stored optima (docs/validation.md). Each
// run's winning motion is re-simulated at h/2 and h/4, under the model's
// uncertain parameters, and replayed in MuJoCo with torque-limited servos
// (with a verdict: would the robot perform it?) and with unlimited ones;
// the rows go to the `validation` table.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "engine/cli/args.h"
#include "engine/cli/commands.h"
#include "engine/store/migrations.h"
#include "engine/store/store.h"
#include "engine/store/stored_run.h"
#include "engine/store/validations.h"
#include "engine/sweep/strict_json.h"
#include "engine/validate/validation.h"

namespace jumpsweep::cli {
namespace {

struct ValidateArgs {
  std::string run, db, sweep;
  bool all = false, json = false, no_mujoco = false, no_robust = false;
  validate::MujocoSettings mujoco;  // the replays' options (defaults: mujoco_settings.h)
  validate::VerdictSettings verdict;
};

// The MuJoCo and verdict options, checked before anything is opened.
void CheckReplayOptions(const ValidateArgs& a) {
  const auto positive = [](double x, const char* name, const char* what) {
    if (!(x > 0) || !std::isfinite(x)) {
      throw UsageError(std::string(name) + " must be a positive number (" + what + ")");
    }
  };
  const validate::MujocoSettings& m = a.mujoco;
  positive(m.kp_Nm_per_rad, "--mujoco-kp", "servo stiffness, N m/rad");
  if (!(m.kv_Nms_per_rad >= 0) || !std::isfinite(m.kv_Nms_per_rad)) {
    throw UsageError("--mujoco-kv must be a number >= 0 (servo damping, N m s/rad)");
  }
  positive(m.contact_timeconst_s, "--mujoco-timeconst", "contact time constant, s");
  positive(m.contact_dampratio, "--mujoco-dampratio", "contact damping ratio");
  positive(m.max_timestep_s, "--mujoco-step", "MuJoCo's first step, s");
  if (m.max_timestep_s > 0.01) throw UsageError("--mujoco-step must be at most 0.01 s (it is a first step, halved until converged)");
  positive(m.step_tolerance_m, "--mujoco-step-tolerance", "change of J_perf at a halving, m");
  if (m.max_halvings < 0 || m.max_halvings > 12) {
    throw UsageError("--mujoco-max-halvings must be an integer from 0 to 12");
  }
  if (!(m.torque_limit_Nm >= 0) || !std::isfinite(m.torque_limit_Nm)) {
    throw UsageError("--mujoco-torque-limit must be a number >= 0 (N m; 0: the run's motor limit)");
  }
  positive(a.verdict.max_tracking_error_deg, "--verdict-tracking-deg", "largest joint tracking error, deg");
  if (!(a.verdict.value_tolerance >= 0) || !(a.verdict.value_tolerance < 1)) {
    throw UsageError("--verdict-value-tolerance must be a number in [0, 1) (relative, 0.02 = 2 %)");
  }
}

// The run keys to validate, read on a read-only connection so that bad
// input is refused before the database is opened for writing (or migrated).
std::vector<std::string> SelectKeys(const store::Database& db, const ValidateArgs& a) {
  try {
    if (!a.run.empty()) {
      if (a.run.find_first_not_of("0123456789abcdef") != std::string::npos) {
        throw UsageError("run key '" + EchoKey(a.run) + "' is not hexadecimal");
      }
      return {store::ResolveKeyIn(db, a.run)};
    }
    if (!a.sweep.empty()) return store::SweepKeysIn(db, a.sweep);
    return store::AllRunKeys(db);
  } catch (const store::QueryError& e) {
    throw UsageError(e.what());
  }
}

std::string Percent(double value, double reference) {
  std::ostringstream o;
  o << std::showpos << std::fixed << std::setprecision(2) << 100 * (value / reference - 1) << "%";
  return o.str();
}

std::string Describe(const RunSpec& s) {
  std::ostringstream o;
  o << VariantName(s.robot) << ", " << TaskName(s.task) << ", masses "
    << (s.masses_name.empty() ? "explicit" : s.masses_name);
  if (s.robot != Variant::kConventional) {
    o << ", k " << s.spring.stiffness_N_per_m << " N/m, theta0 " << s.activation_angle_deg << " deg";
  }
  return o.str();
}

// Three numbers "a, b, c" (or two) with `digits` decimals.
template <size_t N>
std::string Triple(const std::array<double, N>& x, int digits) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits);
  for (size_t i = 0; i < N; ++i) o << (i ? ", " : "") << x[i];
  return o.str();
}

// One MuJoCo row: the outcome against the engine's, the motors, the
// contacts, the flights, and for the torque-limited replay the verdict.
void PrintReplay(const validate::ValidationRow& r) {
  const bool limited = r.scenario == validate::kMujocoLimited;
  std::cout << "  " << r.scenario << " (servos "
            << (limited && r.replay && r.replay->servo_torque_limit_Nm
                    ? "limited to " + Triple(std::array<double, 1>{*r.replay->servo_torque_limit_Nm}, 2) + " N m"
                    : std::string("unlimited"))
            << "): ";
  if (!r.ok || !r.replay) {
    std::cout << "failed: " << r.error << "\n";
    if (limited && r.replay) std::cout << "    verdict: NOT PERFORMED (" << r.replay->verdict << ")\n";
    return;
  }
  const validate::ReplayColumns& c = *r.replay;
  const auto& d = r.details;
  std::cout << std::fixed << std::setprecision(4) << r.performance_m << " m vs the engine's "
            << c.comparison_performance_m << " m (" << std::showpos << std::setprecision(2)
            << 100 * c.performance_gap << std::noshowpos << "%), step " << std::setprecision(2)
            << c.timestep_s * 1e6 << " us (halving changed J by " << std::setprecision(3)
            << c.step_change_m * 1000 << " mm)\n";
  std::cout << "    tracking error (hip, knee, ankle) " << Triple(c.tracking_error_deg, 3)
            << " deg; time " << (limited ? "at" : "beyond") << " the torque limit "
            << Triple(c.at_limit_s, 3) << " s; peak servo torque "
            << Triple(d.value("servo_peak_torque_Nm", std::array<double, 3>{}), 1) << " N m\n";
  std::cout << "    contact (heel, toe): peak normal " << Triple(c.peak_normal_N, 1)
            << " N, peak tangential " << Triple(c.peak_tangential_N, 1) << " N, slip "
            << Triple(c.slip_mm, 2) << " mm; trunk at t_f " << std::setprecision(2)
            << c.final_trunk_angle_deg << " deg\n";
  std::cout << "    flights " << c.flights << " (jumps " << c.jumps << ", unweighting "
            << c.unweightings << "), touchdowns " << c.touchdowns << "; take-off "
            << std::setprecision(4);
  if (r.takeoff_time_s >= 0) std::cout << r.takeoff_time_s << " s";
  else std::cout << "none";
  const auto js_to = d.value("jumpsweep_takeoff_time_s", nlohmann::json());
  if (js_to.is_number()) std::cout << " vs " << js_to.get<double>() << " s";
  std::cout << "; torque RMS difference to the engine (hip, knee, ankle) "
            << Triple(d.value("torque_rms_diff_Nm", std::array<double, 3>{}), 2) << " N m";
  if (d.contains("torque_rms_diff_h4_Nm") && d["torque_rms_diff_h4_Nm"].is_array()) {
    std::cout << " (at h/4 " << Triple(d["torque_rms_diff_h4_Nm"].get<std::array<double, 3>>(), 2) << ")";
  }
  std::cout << "; penetration " << std::setprecision(2) << d.value("max_penetration_m", 0.0) * 1000
            << " mm\n";
  if (limited) {
    std::cout << "    verdict: " << (c.performed.value_or(false) ? "performed" : "NOT PERFORMED (" + c.verdict + ")")
              << "\n";
  }
}

void PrintValidation(const validate::StoredRun& run, const validate::RunValidation& v) {
  using validate::ValidationRow;
  std::cout << std::fixed << std::setprecision(4);
  std::cout << "run " << run.key.substr(0, 12) << " (" << Describe(run.spec) << "): stored "
            << run.performance_m << " m (" << run.status << ")\n";
  std::vector<const ValidationRow*> step, robust, mujoco;
  const ValidationRow* ladder = nullptr;
  for (const ValidationRow& r : v.rows) {
    if (r.kind == ValidationKind::kStep && r.scenario == "ladder") ladder = &r;
    else if (r.kind == ValidationKind::kStep) step.push_back(&r);
    else if (r.kind == ValidationKind::kRobust) robust.push_back(&r);
    else mujoco.push_back(&r);
  }
  const auto feas = [](const ValidationRow& r) {
    return !r.ok ? std::string("failed: ") + r.error : (*r.feasible ? "feasible" : "infeasible");
  };
  if (!step.empty()) {
    const double nominal = step[0]->performance_m;
    std::cout << "  step size:";
    for (const ValidationRow* r : step) {
      std::cout << "  h = " << std::setprecision(3) << r->dt_s * 1000 << " ms " << std::setprecision(4)
                << r->performance_m << " m";
      if (r != step[0]) std::cout << " (" << Percent(r->performance_m, nominal) << ")";
      std::cout << " " << feas(*r) << ";";
    }
    if (step.size() >= 3 && step[0]->ok && step[1]->ok && step[2]->ok) {
      const double p = validate::ObservedOrder(step[0]->performance_m, step[1]->performance_m,
                                               step[2]->performance_m);
      if (std::isfinite(p)) std::cout << "  observed order " << std::setprecision(2) << p;
      else std::cout << "  observed order n/a (the differences are not monotone)";
    }
    std::cout << "\n";
    if (ladder && ladder->ok) {
      std::cout << "  ladder: " << (*ladder->feasible ? "converged" : "NOT converged") << ", drift "
                << std::setprecision(2) << 100 * ladder->details.value("drift", 0.0) << " % (limit "
                << 100 * run.spec.limits.step_drift << " %)\n";
      for (const auto& why : ladder->violations) std::cout << "    ladder: " << why << "\n";
      std::cout << std::setprecision(4);
    }
    for (const ValidationRow* r : step) {
      for (const auto& why : r->violations) std::cout << "    " << r->scenario << ": " << why << "\n";
    }
  }
  if (!robust.empty()) {
    double worst = INFINITY, worst_ratio = 0;
    std::string worst_name;
    int infeasible = 0;
    for (const ValidationRow* r : robust) {
      if (!r->ok || !*r->feasible) ++infeasible;
      worst_ratio = std::max(worst_ratio, r->details.value("torque_ratio", 0.0));
      if (r->ok && r->performance_m < worst) {
        worst = r->performance_m;
        worst_name = r->scenario;
      }
    }
    std::cout << "  robustness: worst " << worst << " m (" << worst_name << ", "
              << Percent(worst, step.empty() ? run.performance_m : step[0]->performance_m) << ") over "
              << robust.size() << " scenarios; " << (infeasible ? std::to_string(infeasible) + " infeasible:" : "all feasible");
    for (const ValidationRow* r : robust) {
      if (!r->ok || !*r->feasible) std::cout << " " << r->scenario;
    }
    std::cout << "; peak torque up to " << std::setprecision(3) << worst_ratio << " x the limit\n";
  }
  for (const ValidationRow* r : mujoco) PrintReplay(*r);
}

// A MuJoCo row's own columns (the names of schema/010_mujoco_limited.sql).
nlohmann::json ReplayJson(const validate::ReplayColumns& c, bool ok) {
  using nlohmann::json;
  const auto num = [ok](double x) { return ok && std::isfinite(x) ? json(x) : json(nullptr); };
  json j = {{"servo_torque_limit_Nm", c.servo_torque_limit_Nm ? json(*c.servo_torque_limit_Nm) : json(nullptr)},
            {"comparison_performance_m", c.comparison_performance_m},
            {"mujoco_timestep_s", c.timestep_s},
            {"step_change_m", std::isfinite(c.step_change_m) ? json(c.step_change_m) : json(nullptr)},
            {"performed", c.performed ? json(*c.performed) : json(nullptr)},
            {"verdict", c.verdict.empty() ? json(nullptr) : json(c.verdict)}};
  if (!ok) return j;
  const char* joints[3] = {"hip", "knee", "ankle"};
  const char* points[2] = {"heel", "toe"};
  j["performance_gap"] = num(c.performance_gap);
  for (int i = 0; i < 3; ++i) {
    j[std::string("at_limit_") + joints[i] + "_s"] = num(c.at_limit_s[i]);
    j[std::string("tracking_error_") + joints[i] + "_deg"] = num(c.tracking_error_deg[i]);
  }
  for (int i = 0; i < 2; ++i) {
    j[std::string("peak_normal_") + points[i] + "_N"] = num(c.peak_normal_N[i]);
    j[std::string("peak_tangential_") + points[i] + "_N"] = num(c.peak_tangential_N[i]);
    j[std::string("slip_") + points[i] + "_mm"] = num(c.slip_mm[i]);
  }
  j["final_trunk_angle_deg"] = num(c.final_trunk_angle_deg);
  j["flights"] = c.flights;
  j["jumps"] = c.jumps;
  j["unweightings"] = c.unweightings;
  j["touchdowns"] = c.touchdowns;
  return j;
}

nlohmann::json ValidationJson(const validate::StoredRun& run, const validate::RunValidation& v) {
  nlohmann::json j;
  j["key"] = run.key;
  j["status"] = run.status;
  j["stored_performance_m"] = run.performance_m;
  j["comparison_performance_m"] = v.comparison_performance_m;
  j["rows"] = nlohmann::json::array();
  for (const auto& r : v.rows) {
    j["rows"].push_back({{"scenario", r.scenario},
                         {"kind", ValidationKindName(r.kind)},
                         {"dt_s", r.dt_s},
                         {"status", store::ValidationStatusName(r.ok)},
                         {"error", r.error},
                         {"performance_m", r.ok || r.kind != ValidationKind::kMujoco ? nlohmann::json(r.performance_m) : nlohmann::json(nullptr)},
                         {"takeoff_time_s", r.takeoff_time_s < 0 ? nlohmann::json(nullptr) : nlohmann::json(r.takeoff_time_s)},
                         {"feasible", r.feasible ? nlohmann::json(*r.feasible) : nlohmann::json(nullptr)},
                         {"violations", r.violations},
                         {"details", r.details}});
    if (r.replay) j["rows"].back()["replay"] = ReplayJson(*r.replay, r.ok);
  }
  return j;
}

int RunValidate(const ValidateArgs& a) {
  const int selectors = !a.run.empty() + !a.sweep.empty() + a.all;
  if (selectors != 1) throw UsageError("validate: give exactly one of RUN, --sweep NAME or --all");
  CheckReplayOptions(a);
  const std::string path = DatabasePath(a.db);
  if (!std::filesystem::exists(path)) throw UsageError("no database at '" + path + "'");

  // Check the input read-only: the keys, and each run's stored motion.
  std::vector<validate::StoredRun> runs;
  std::vector<std::string> skipped, damaged;
  {
    store::Database db(path, /*read_only=*/true);
    store::CheckNotNewer(store::SchemaVersion(db));
    for (const std::string& key : SelectKeys(db, a)) {
      std::string why;
      bool corrupt = false;
      if (auto r = store::LoadStoredRun(db, key, &why, &corrupt)) runs.push_back(std::move(*r));
      else (corrupt ? damaged : skipped).push_back(why);
    }
  }
  // One run asked for: its damage is the answer (exit 4, corruption).
  if (!a.run.empty() && !damaged.empty()) throw store::DbError(damaged.at(0));
  if (!a.run.empty() && runs.empty()) throw UsageError(skipped.at(0));

  validate::ValidateOptions options;
  options.mujoco = !a.no_mujoco;
  options.robustness = !a.no_robust;
  options.mujoco_settings = a.mujoco;
  options.verdict = a.verdict;
  store::Store store = store::Store::Open(path, /*read_only=*/false);
  nlohmann::json out = nlohmann::json::array();
  int failed_rows = 0, not_performed = 0;
  for (const validate::StoredRun& run : runs) {
    const validate::RunValidation v = validate::ValidateMotion(run, options);
    store::Validations(store).Write(v, EngineVersion(), GitCommit());
    for (const auto& r : v.rows) {
      failed_rows += !r.ok;
      not_performed += r.replay && r.replay->performed && !*r.replay->performed;
    }
    if (a.json) out.push_back(ValidationJson(run, v));
    else PrintValidation(run, v);
  }
  if (a.json) {
    std::cout << out.dump(2) << "\n";
  } else {
    for (const auto& why : skipped) std::cout << "skipped: " << why << "\n";
    std::cout << "validated " << runs.size() << " run(s) into " << path;
    if (options.mujoco) std::cout << "; " << not_performed << " not performed by the torque-limited robot";
    if (failed_rows) std::cout << "; " << failed_rows << " re-simulation(s) failed (see above)";
    std::cout << "\n";
  }
  // Damaged runs were left out, the others validated: say which, exit 4.
  for (const auto& why : damaged) std::cerr << "jumpsweep: database error: " << why << "\n";
  if (!damaged.empty()) {
    std::cerr << "jumpsweep: " << damaged.size() << " run(s) not validated: their stored motion "
              << "is damaged\n";
    return kExitDbError;
  }
  return failed_rows ? kExitRunsFailed : kExitOk;
}

}  // namespace

void AddValidateCommand(CLI::App& app, CommandFn* run) {
  auto a = std::make_shared<ValidateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "validate",
      "Re-simulate stored optima at dt/2 and dt/4, under uncertain parameters, and in MuJoCo "
      "(torque-limited, with a verdict: would the robot perform it? and unlimited)");
  cmd->add_option("run", a->run, "Run key (or a unique prefix)");
  cmd->add_option("--sweep", a->sweep, "Every run of this sweep");
  cmd->add_flag("--all", a->all, "Every run in the database");
  cmd->add_option("--db", a->db, "Database file");
  cmd->add_flag("--json", a->json, "Print the rows as JSON");
  cmd->add_flag("--no-mujoco", a->no_mujoco, "Skip the MuJoCo replays");
  cmd->add_flag("--no-robust", a->no_robust, "Skip the robustness scenarios");
  validate::MujocoSettings& m = a->mujoco;
  cmd->add_option("--mujoco-kp", m.kp_Nm_per_rad, "Servo stiffness, N m/rad")->capture_default_str();
  cmd->add_option("--mujoco-kv", m.kv_Nms_per_rad, "Servo damping, N m s/rad")->capture_default_str();
  cmd->add_option("--mujoco-timeconst", m.contact_timeconst_s, "Contact time constant (solref), s")
      ->capture_default_str();
  cmd->add_option("--mujoco-dampratio", m.contact_dampratio, "Contact damping ratio (solref)")
      ->capture_default_str();
  cmd->add_option("--mujoco-step", m.max_timestep_s,
                  "MuJoCo's first step, s (halved on an instability, then until J changes less than "
                  "--mujoco-step-tolerance)")
      ->capture_default_str();
  cmd->add_option("--mujoco-step-tolerance", m.step_tolerance_m,
                  "A halving of the step must change J_perf by less than this, m")
      ->capture_default_str();
  cmd->add_option("--mujoco-max-halvings", m.max_halvings, "Halvings of the step at most")
      ->capture_default_str();
  cmd->add_option("--mujoco-torque-limit", m.torque_limit_Nm,
                  "The limited servos' |tau| limit, N m (0: the run's motor limit, 1.01 x limits.torque)")
      ->capture_default_str();
  cmd->add_option("--verdict-tracking-deg", a->verdict.max_tracking_error_deg,
                  "Performed: every joint tracks within this, deg")
      ->capture_default_str();
  cmd->add_option("--verdict-value-tolerance", a->verdict.value_tolerance,
                  "Performed: J_perf at least (1 - this) x the engine's value (relative)")
      ->capture_default_str();
  cmd->callback([a, run] { *run = [a] { return RunValidate(*a); }; });
}

}  // namespace jumpsweep::cli
