// jumpsweep optimize: one multi-start optimization.
#include <atomic>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "engine/cli/args.h"
#include "engine/cli/commands.h"
#include "engine/cli/motion_print.h"
#include "engine/common/output_file.h"
#include "engine/pipeline/optimize.h"
#include "engine/run/optimize_run.h"
#include "engine/sim/timeseries.h"

namespace jumpsweep::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void OnStopSignal(int) { g_stop.store(true); }

struct OptimizeArgs {
  std::vector<std::string> sets;
  std::vector<std::string> designs;  // KEY=LO:HI
  std::string csv;
  bool json = false;
  int jobs = 0;
  bool check_gradient = false;
  bool ceres_report = false;
  std::string db;  // also store the run (as a run in no sweep)
  bool no_reuse = false;  // do not start from the database's stored motions
};

void PrintHuman(const RunSpec& spec, const RunResult& r, const OptimizeArgs& args) {
  const MotionSummary& s = r.summary;
  std::cout << std::fixed << std::setprecision(4);
  std::cout << "run: " << VariantName(spec.robot) << ", " << TaskName(spec.task);
  if (spec.robot != Variant::kConventional) {
    std::cout << ", k = " << spec.spring.stiffness_N_per_m << " N/m, theta0 = "
              << spec.activation_angle_deg << " deg";
  }
  std::cout << ", masses " << (spec.masses_name.empty() ? "explicit" : spec.masses_name)
            << ", " << spec.search.evaluations << " global evaluations, " << spec.starts
            << " local starts, " << spec.search.polish << " polished\n";
  std::cout << "status: " << StatusName(r.status) << (r.error.empty() ? "" : " (" + r.error + ")") << "\n";
  if (r.status != RunStatus::kFailed) {
    if (spec.task == Task::kVertical) {
      std::cout << "jump height (COM at t_f above standing): " << s.jump_height_m << " m\n";
    } else {
      std::cout << "jump distance (COM travel in x):         " << s.jump_distance_m << " m\n";
    }
    if (!r.worst_scenario.empty()) {
      std::cout << "robust value (worst case over the nominal model and " << spec.robust.size()
                << " scenario(s)): " << r.robust_performance << " m, at " << r.worst_scenario << "\n";
    }
    if (!r.design.empty()) {
      std::cout << "design (optimized with the motion):";
      for (const auto& [name, value] : r.design) std::cout << " " << name << " = " << value;
      std::cout << "\n";
    }
    PrintMotionSummary(std::cout, RowSpec(spec, r.starts[r.best_start]), s);
    if (!r.ladder.steps.empty()) PrintLadder(std::cout, r.ladder);
  }
  std::cout << "starts:\n  #  origin  guess                                status      perf_m    cost        iters "
               "termination      time_s\n";
  for (const auto& st : r.starts) {
    std::cout << "  " << std::setw(2) << st.index << " " << std::left << std::setw(7) << OriginName(st.origin)
              << " " << std::setw(36) << st.guess
              << " " << std::setw(11) << StatusName(st.status) << std::right << std::setw(8) << st.performance
              << "  " << std::scientific << std::setprecision(3) << st.final_cost << std::fixed
              << std::setprecision(4) << "  " << std::setw(5) << st.iterations << " " << std::left
              << std::setw(16) << st.termination << std::right << std::setw(7) << st.wall_time_s
              << (st.index == r.best_start ? "  <- best" : "") << "\n";
  }
  std::cout << "wall time: " << r.wall_time_s << " s\n";
  if (!args.csv.empty()) std::cout << "time series written to " << args.csv << "\n";
}

int RunOptimize(const OptimizeArgs& args) {
  nlohmann::json keys = ParseSetArguments(args.sets);
  for (const std::string& d : args.designs) ApplyDesignArgument(d, &keys);
  RunSpec spec = ResolveRunSpec(keys);
  if (!args.csv.empty()) CheckOutputPath(args.csv, "--csv file");  // before the search, not after
  spec.solver.print_ceres_report = args.ceres_report;
  run::OptimizeOptions opt;
  opt.jobs = args.jobs;
  opt.db = args.db;
  opt.reuse = !args.no_reuse;
  opt.log = &std::cerr;
  opt.stop = &g_stop;
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  run::OptimizeOutput out;
  try {
    out = run::OptimizeRun(spec, opt);
  } catch (const run::Interrupted&) {
    std::cerr << "interrupted: nothing stored" << (args.db.empty() ? "" : " (the run is pending again)")
              << "\n";
    return kExitInterrupted;
  }
  const RunResult& r = out.result;
  if (!args.csv.empty() && !r.samples.empty()) {
    std::ostringstream os;
    WriteTimeSeriesCsv(os, r.samples);
    WriteFileAtomically(args.csv, os.str(), "--csv file");
  }
  nlohmann::json grad;
  if (args.check_gradient && !r.free_points.empty()) {
    const GradientCheck g = CheckGradient(spec, r.free_points);
    grad = {{"max_relative_error", g.max_relative_error},
            {"worst_parameter", g.worst_parameter},
            {"switch_parameters", g.switch_parameters}};
  }
  if (args.json) {
    nlohmann::json j = run::OptimizeJson(spec, out);
    if (!grad.is_null()) j["gradient_check"] = grad;
    std::cout << j.dump(2) << "\n";
  } else {
    PrintHuman(spec, r, args);
    if (!grad.is_null()) std::cout << "gradient check at the optimum: " << grad.dump() << "\n";
  }
  return kExitOk;
}

}  // namespace

void AddOptimizeCommand(CLI::App& app, CommandFn* run) {
  auto args = std::make_shared<OptimizeArgs>();
  CLI::App* cmd = app.add_subcommand("optimize", "Run one multi-start optimization");
  cmd->add_option("--set", args->sets, "Run key KEY=VALUE (repeatable)");
  cmd->add_option("--design", args->designs,
                  "Design key KEY=LO:HI optimized with the motion (repeatable; the run key "
                  "'design'): spring.stiffness, spring.activation_angle_deg, spring.r_knee, "
                  "spring.r_ankle, masses, leg.trunk, leg.thigh, leg.calf, leg.heel, leg.toe, "
                  "leg.thigh_fraction, leg.foot_length");
  cmd->add_option("--csv", args->csv, "Write the winning trajectory's time series to FILE");
  cmd->add_flag("--json", args->json, "Print the result as one JSON document");
  cmd->add_option("--jobs", args->jobs, "Threads, 1..1024 (default: all cores)")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--db", args->db,
                  "Also store the run in this database (a run in no sweep), and start also from "
                  "the winners of its compatible runs there");
  cmd->add_flag("--no-reuse", args->no_reuse,
                "With --db: do not start from the database's stored motions");
  cmd->add_flag("--ceres-report", args->ceres_report,
                 "Print Ceres' full report for every LM start and continuation stage (stderr)");
  cmd->add_flag("--check-gradient", args->check_gradient,
                "Compare the exact Jacobian with central differences at the optimum");
  cmd->callback([args, run] { *run = [args] { return RunOptimize(*args); }; });
}

}  // namespace jumpsweep::cli
