// jumpsweep validate: trust in stored optima (README "Validation"). Each
// run's winning motion is re-simulated at h/2 and h/4, under the model's
// uncertain parameters, and replayed in MuJoCo; the rows go to the
// `validation` table.
#include <algorithm>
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
#include "engine/validate/validation.h"

namespace jumpsweep::cli {
namespace {

struct ValidateArgs {
  std::string run, db, sweep;
  bool all = false, json = false, no_mujoco = false, no_robust = false;
};

// The run keys to validate, read on a read-only connection so that bad
// input is refused before the database is opened for writing (or migrated).
std::vector<std::string> SelectKeys(const store::Database& db, const ValidateArgs& a) {
  std::vector<std::string> keys;
  if (!a.run.empty()) {
    if (a.run.find_first_not_of("0123456789abcdef") != std::string::npos) {
      throw UsageError("run key '" + a.run + "' is not hexadecimal");
    }
    store::Statement st(db, "SELECT key FROM runs WHERE substr(key, 1, ?) = ? ORDER BY key LIMIT 2");
    st.Bind(1, static_cast<int64_t>(a.run.size())).Bind(2, a.run);
    while (st.Step()) keys.push_back(st.ColumnText(0));
    if (keys.empty()) throw UsageError("no run with key " + a.run + " in " + db.path());
    if (keys.size() > 1) throw UsageError("run key prefix " + a.run + " is ambiguous; give more digits");
    return keys;
  }
  if (!a.sweep.empty()) {
    store::Statement exists(db, "SELECT 1 FROM sweeps WHERE name = ?");
    exists.Bind(1, a.sweep);
    if (!exists.Step()) throw UsageError("no sweep named '" + a.sweep + "' in " + db.path());
    store::Statement st(db, "SELECT run_key FROM sweep_runs WHERE sweep_name = ? ORDER BY position, run_key");
    st.Bind(1, a.sweep);
    while (st.Step()) keys.push_back(st.ColumnText(0));
    return keys;
  }
  store::Statement st(db, "SELECT key FROM runs ORDER BY key");
  while (st.Step()) keys.push_back(st.ColumnText(0));
  return keys;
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

void PrintValidation(const validate::StoredRun& run, const validate::RunValidation& v) {
  using validate::ValidationRow;
  std::cout << std::fixed << std::setprecision(4);
  std::cout << "run " << run.key.substr(0, 12) << " (" << Describe(run.spec) << "): stored "
            << run.performance_m << " m (" << run.status << ")\n";
  std::vector<const ValidationRow*> step, robust;
  const ValidationRow* mujoco = nullptr;
  const ValidationRow* ladder = nullptr;
  for (const ValidationRow& r : v.rows) {
    if (r.kind == "step" && r.scenario == "ladder") ladder = &r;
    else if (r.kind == "step") step.push_back(&r);
    else if (r.kind == "robust") robust.push_back(&r);
    else mujoco = &r;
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
                << 100 * LimitsOf(run.spec).step_drift << " %)\n";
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
  if (mujoco) {
    if (!mujoco->ok) {
      std::cout << "  mujoco: failed: " << mujoco->error << "\n";
    } else {
      const auto& d = mujoco->details;
      const double js = d["jumpsweep_performance_m"].get<double>();
      std::cout << "  mujoco: " << mujoco->performance_m << " m vs " << js << " m ("
                << Percent(mujoco->performance_m, js) << "), take-off " << std::setprecision(4)
                << mujoco->takeoff_time_s << " vs " << d["jumpsweep_takeoff_time_s"].get<double>()
                << " s, torque RMS difference (hip, knee, ankle) " << std::setprecision(2);
      for (int j = 0; j < 3; ++j) std::cout << (j ? ", " : "") << d["torque_rms_diff_Nm"][j].get<double>();
      std::cout << " N m (stance ";
      for (int j = 0; j < 3; ++j) std::cout << (j ? ", " : "") << d["stance_torque_rms_diff_Nm"][j].get<double>();
      std::cout << "; against jumpsweep at h/4 ";
      if (d["torque_rms_diff_h4_Nm"].is_array()) {
        for (int j = 0; j < 3; ++j) std::cout << (j ? ", " : "") << d["torque_rms_diff_h4_Nm"][j].get<double>();
      }
      std::cout << "), tracking " << std::setprecision(2) << d["max_tracking_error_rad"].get<double>() * 1000
                << " mrad, penetration " << d["max_penetration_m"].get<double>() * 1000 << " mm\n";
    }
  }
}

nlohmann::json ValidationJson(const validate::StoredRun& run, const validate::RunValidation& v) {
  nlohmann::json j;
  j["key"] = run.key;
  j["status"] = run.status;
  j["stored_performance_m"] = run.performance_m;
  j["rows"] = nlohmann::json::array();
  for (const auto& r : v.rows) {
    j["rows"].push_back({{"scenario", r.scenario},
                         {"kind", r.kind},
                         {"dt_s", r.dt_s},
                         {"status", r.ok ? "ok" : "failed"},
                         {"error", r.error},
                         {"performance_m", r.ok || r.kind != "mujoco" ? nlohmann::json(r.performance_m) : nlohmann::json(nullptr)},
                         {"takeoff_time_s", r.takeoff_time_s < 0 ? nlohmann::json(nullptr) : nlohmann::json(r.takeoff_time_s)},
                         {"feasible", r.feasible ? nlohmann::json(*r.feasible) : nlohmann::json(nullptr)},
                         {"violations", r.violations},
                         {"details", r.details}});
  }
  return j;
}

int RunValidate(const ValidateArgs& a) {
  const int selectors = !a.run.empty() + !a.sweep.empty() + a.all;
  if (selectors != 1) throw UsageError("validate: give exactly one of RUN, --sweep NAME or --all");
  const std::string path = DatabasePath(a.db);
  if (!std::filesystem::exists(path)) throw UsageError("no database at '" + path + "'");

  // Check the input read-only: the keys, and each run's stored motion.
  std::vector<validate::StoredRun> runs;
  std::vector<std::string> skipped;
  {
    store::Database db(path, /*read_only=*/true);
    store::CheckNotNewer(store::SchemaVersion(db));
    for (const std::string& key : SelectKeys(db, a)) {
      std::string why;
      if (auto r = validate::LoadStoredRun(db, key, &why)) runs.push_back(std::move(*r));
      else skipped.push_back(why);
    }
  }
  if (!a.run.empty() && runs.empty()) throw UsageError(skipped.at(0));

  validate::ValidateOptions options;
  options.mujoco = !a.no_mujoco;
  options.robustness = !a.no_robust;
  store::Store store = store::Store::Open(path, /*read_only=*/false);
  nlohmann::json out = nlohmann::json::array();
  int failed_rows = 0;
  for (const validate::StoredRun& run : runs) {
    const validate::RunValidation v =
        validate::ValidateMotion(run.key, run.spec, run.free_points, run.performance_m, options);
    validate::WriteValidation(store, v, EngineVersion(), GitCommit());
    for (const auto& r : v.rows) failed_rows += !r.ok;
    if (a.json) out.push_back(ValidationJson(run, v));
    else PrintValidation(run, v);
  }
  if (a.json) {
    std::cout << out.dump(2) << "\n";
  } else {
    for (const auto& why : skipped) std::cout << "skipped: " << why << "\n";
    std::cout << "validated " << runs.size() << " run(s) into " << path;
    if (failed_rows) std::cout << "; " << failed_rows << " re-simulation(s) failed (see above)";
    std::cout << "\n";
  }
  return failed_rows ? kExitRunsFailed : kExitOk;
}

}  // namespace

void AddValidateCommand(CLI::App& app, CommandFn* run) {
  auto a = std::make_shared<ValidateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "Re-simulate stored optima at dt/2 and dt/4, under uncertain parameters, and in MuJoCo");
  cmd->add_option("run", a->run, "Run key (or a unique prefix)");
  cmd->add_option("--sweep", a->sweep, "Every run of this sweep");
  cmd->add_flag("--all", a->all, "Every run in the database");
  cmd->add_option("--db", a->db, "Database file");
  cmd->add_flag("--json", a->json, "Print the rows as JSON");
  cmd->add_flag("--no-mujoco", a->no_mujoco, "Skip the MuJoCo replay");
  cmd->add_flag("--no-robust", a->no_robust, "Skip the robustness scenarios");
  cmd->callback([a, run] { *run = [a] { return RunValidate(*a); }; });
}

}  // namespace jumpsweep::cli
