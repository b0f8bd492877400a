// jumpsweep simulate: one motion, no optimization.
#include <iomanip>
#include <iostream>
#include <sstream>

#include "engine/cli/args.h"
#include "engine/cli/commands.h"
#include "engine/cli/motion_print.h"
#include "engine/common/output_file.h"
#include "engine/run/simulate_run.h"
#include "engine/sim/timeseries.h"

namespace jumpsweep::cli {
namespace {

struct SimulateArgs {
  std::vector<std::string> sets;
  std::string csv;
  bool json = false;
};

int RunSimulate(const SimulateArgs& args) {
  const run::SimulateInput in = run::ResolveSimulateInput(ParseSetArguments(args.sets));
  const RunSpec& spec = in.spec;
  if (!args.csv.empty()) CheckOutputPath(args.csv, "--csv file");
  const run::ChosenMotion motion = run::ChooseMotion(spec, in.init);
  const std::string& init = motion.origin;
  const run::SimulateOutput out = run::SimulateRun(spec, motion.free_points);
  const Trajectory<double>& tr = out.trajectory;
  const MotionVerdict& verdict = out.verdict;
  const MotionSummary& s = out.at_h();
  if (!args.csv.empty()) {
    std::ostringstream os;
    WriteTimeSeriesCsv(os, TimeSeriesRows(tr));
    WriteFileAtomically(args.csv, os.str(), "--csv file");
  }
  if (args.json) {
    std::cout << run::SimulateSummaryJson(out, init).dump(2) << "\n";
    return kExitOk;
  }
  std::cout << std::fixed << std::setprecision(4);
  std::cout << "motion: " << init << " (" << VariantName(spec.robot) << ", " << TaskName(spec.task)
            << ", t_f = " << spec.sim.t_final_s << " s, " << spec.sim.NumSteps() << " steps)\n";
  if (!tr.ok) std::cout << "simulation FAILED: " << tr.error << "\n";
  std::cout << "COM height at t_f above standing: " << s.jump_height_m << " m\n";
  std::cout << "COM travel in x:                  " << s.jump_distance_m << " m\n";
  PrintMotionSummary(std::cout, spec, s);
  PrintLadder(std::cout, verdict.nominal);
  std::cout << "feasible (MODEL.md 7):            " << (verdict.feasible ? "yes" : "no") << "\n";
  for (const auto& v : verdict.violations) std::cout << "  - " << v << "\n";
  if (!args.csv.empty()) std::cout << "time series written to " << args.csv << "\n";
  return kExitOk;
}

}  // namespace

void AddSimulateCommand(CLI::App& app, CommandFn* run) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand("simulate", "Simulate one motion without optimizing");
  cmd->add_option("--set", args->sets, "Run key KEY=VALUE (repeatable); init=linear|hold-extend|sequenced");
  cmd->add_option("--csv", args->csv, "Write the per-step time series to FILE");
  cmd->add_flag("--json", args->json, "Print the summary as one JSON object");
  cmd->callback([args, run] { *run = [args] { return RunSimulate(*args); }; });
}

}  // namespace jumpsweep::cli
