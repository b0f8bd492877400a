// jumpsweep run: expand a sweep, skip what is finished, run the rest.
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "engine/cli/args.h"
#include "engine/cli/commands.h"
#include "engine/cli/progress.h"
#include "engine/run/sweep_run.h"
#include "engine/store/run_queue.h"

namespace jumpsweep::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop.store(true); }

struct RunArgs {
  std::string sweep, db, shard;
  int jobs = 0;
  bool dry_run = false, retry_failed = false, allow_large = false, no_cross_seed = false, no_reuse = false;
  int cross_seed_passes = 8;
};

// "I/N" or "auto/N" (I from SLURM_ARRAY_TASK_ID), 0 <= I < N.
std::pair<int, int> ParseShard(const std::string& s) {
  const size_t slash = s.find('/');
  if (slash == std::string::npos) throw UsageError("--shard must be I/N or auto/N, got '" + s + "'");
  std::string i = s.substr(0, slash);
  const std::string n = s.substr(slash + 1);
  if (i == "auto") {
    const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
    if (!id) throw UsageError("--shard auto/N needs SLURM_ARRAY_TASK_ID in the environment");
    i = id;
  }
  int ii, nn;
  try {
    size_t p1, p2;
    ii = std::stoi(i, &p1);
    nn = std::stoi(n, &p2);
    if (p1 != i.size() || p2 != n.size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw UsageError("--shard must be I/N with integers, got '" + s + "'");
  }
  if (nn < 1 || ii < 0 || ii >= nn) throw UsageError("--shard I/N needs 0 <= I < N, got '" + s + "'");
  return {ii, nn};
}

int RunRun(const RunArgs& args) {
  SweepOptions sopt;
  sopt.allow_large = args.allow_large;
  Sweep sweep = LoadSweep(args.sweep, sopt);  // SpecError: exit 2, nothing written
  std::string shard_label;
  if (!args.shard.empty()) {
    const auto [i, n] = ParseShard(args.shard);
    std::vector<SweepRun> mine;
    for (auto& r : sweep.runs) {
      if (sched::ShardOf(r.key, n) == i) mine.push_back(std::move(r));
    }
    sweep.runs = std::move(mine);
    shard_label = std::to_string(i) + "/" + std::to_string(n);
  }
  const std::string db_path = DatabasePath(args.db);
  std::vector<std::string> keys;
  for (const auto& r : sweep.runs) keys.push_back(r.key);

  if (args.dry_run) {
    std::map<std::string, RunStatus> st;
    if (std::filesystem::exists(db_path)) {
      store::Store db = store::Store::Open(db_path, true);
      st = store::RunQueue(db).Statuses(keys);
    }
    int to_run = 0, cached = 0;
    // Besides the columns below, every key whose value differs between the
    // sweep's runs (an axis such as limits.torque), absent keys as "-".
    const std::set<std::string> shown = {"robot", "task", "spring.stiffness",
                                         "spring.activation_angle_deg", "masses", "design", "robust"};
    // A key varies when some run's value (or its absence) differs from the
    // first run's: one pass over the runs, whatever the sweep's size.
    std::set<std::string> varying;
    const auto differs = [&](const nlohmann::json& a, const nlohmann::json& b, const std::string& k) {
      return a.contains(k) != b.contains(k) || (a.contains(k) && a[k] != b[k]);
    };
    if (!sweep.runs.empty()) {
      const nlohmann::json& first = sweep.runs.front().canonical;
      for (const auto& r : sweep.runs) {
        for (const nlohmann::json* side : {&first, &r.canonical}) {
          for (auto it = side->begin(); it != side->end(); ++it) {
            if (!shown.count(it.key()) && differs(first, r.canonical, it.key())) varying.insert(it.key());
          }
        }
      }
    }
    for (const auto& r : sweep.runs) {
      const auto it = st.find(r.key);
      const std::string s = it == st.end() ? "new" : StatusName(it->second);
      const bool done = it != st.end() && IsFinished(it->second) &&
                        !(it->second == RunStatus::kFailed && args.retry_failed);
      (done ? cached : to_run)++;
      std::cout << (done ? "cached " : "run    ") << r.key.substr(0, 12) << "  " << std::setw(10)
                << std::left << s << std::right << "  " << r.canonical["robot"].get<std::string>()
                << " " << r.canonical["task"].get<std::string>() << " k="
                << r.canonical["spring.stiffness"] << " theta0=" << r.canonical["spring.activation_angle_deg"]
                << " masses=" << r.canonical["masses"].dump()
                << (r.canonical.contains("design") ? " design=" + r.canonical["design"].dump() : "")
                << (r.canonical.contains("robust")
                        ? " robust=" + std::to_string(r.canonical["robust"].size()) + " scenarios"
                        : "");
      for (const std::string& k : varying) {
        std::cout << " " << k << "=" << (r.canonical.contains(k) ? r.canonical[k].dump() : "-");
      }
      std::cout << "\n";
    }
    std::cout << "sweep " << sweep.name << ": " << sweep.runs.size() << " unique runs ("
              << sweep.expanded_count << " expanded" << (shard_label.empty() ? "" : ", shard " + shard_label)
              << "), " << to_run << " to run, " << cached << " cached\n";
    return kExitOk;
  }

  store::Store db = store::Store::Open(db_path);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  run::SweepRunOptions opt;
  opt.jobs = args.jobs;
  opt.retry_failed = args.retry_failed;
  opt.reuse = !args.no_reuse;
  opt.cross_seed = !args.no_cross_seed;
  opt.cross_seed_passes = args.cross_seed_passes;
  opt.shard = shard_label;
  opt.log = &std::cerr;
  opt.stop = &g_stop;
  ProgressDisplay display(&std::cerr, isatty(STDERR_FILENO));
  opt.on_progress = [&display](const sched::SchedulerProgress& p) { display.Update(p); };
  const run::SweepRunReport rep = run::RunSweep(db, sweep, args.sweep, opt);
  if (rep.interrupted) {
    std::cerr << (rep.runs.interrupted
                      ? "interrupted: finished runs are kept, in-flight runs returned to pending\n"
                      : "interrupted during cross-seeding: finished runs of the pass are kept\n");
    std::cerr.flush();
    std::cout.flush();
    std::_Exit(kExitInterrupted);
  }
  bool cross_seed_left = false;  // to another process, or to runs not finished
  if (rep.cross_seeded) {
    const crossseed::CrossSeedReport& cs = rep.cross_seed;
    if (!cs.skipped.empty()) {
      cross_seed_left = true;
      std::cerr << "cross-seeding not done now: " << cs.skipped << "\n";
    } else {
      std::cerr << "cross-seeding: " << cs.passes << " pass(es), " << cs.improved
                << " improvement(s) by this process, "
                << (cs.converged ? "converged (no run improved in the last pass)"
                                 : "NOT converged (raise --cross-seed-passes)")
                << "\n";
    }
  } else if (!shard_label.empty()) {
    std::cerr << "cross-seeding skipped for a shard: run the sweep on the merged database\n";
  }
  const int failed = rep.failed;
  std::cerr << "done in " << rep.runs.wall_time_s << " s: ok " << rep.runs.ok << ", infeasible "
            << rep.runs.infeasible << ", failed " << rep.runs.failed << " (this process)\n";
  // Runs this process could not claim: the sweep is not finished. Say who
  // holds them, and exit non-zero.
  const std::vector<store::Lease>& left = rep.unfinished;
  if (!left.empty()) {
    std::map<std::string, int> by_holder;
    const double now = store::NowUnix();
    for (const store::Lease& l : left) {
      std::ostringstream h;
      if (l.host.empty() || !(l.expires_at > 0)) {
        h << "pending (returned by another process after this one stopped claiming)";
      } else {
        h << "host " << l.host << " pid " << l.pid << ", lease expires in "
          << static_cast<int64_t>(std::max(l.expires_at - now, 0.0)) << " s"
          << (l.holder_gone ? " (that process is gone: the next run here reclaims them)" : "");
      }
      ++by_holder[h.str()];
    }
    std::cerr << left.size()
              << " run(s) of this sweep are not finished, held by other processes:\n";
    for (const auto& [holder, n] : by_holder)
      std::cerr << "  " << n << " run(s): " << holder << "\n";
    std::cerr << "run `jumpsweep run` again when they are done or their leases expire "
                 "(`jumpsweep status` shows them)\n";
    return kExitUnfinished;
  }
  if (cross_seed_left) {
    std::cerr << "the sweep is not finished: run it again to cross-seed it\n";
    return kExitUnfinished;
  }
  if (failed > 0) {
    std::cerr << failed << " run(s) of this sweep failed; see `jumpsweep status`\n";
    return kExitRunsFailed;
  }
  return kExitOk;
}

}  // namespace

void AddRunCommand(CLI::App& app, CommandFn* run) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a sweep into the database (resumable)");
  cmd->add_option("sweep", a->sweep, "Sweep file (JSON)")->required();
  cmd->add_option("--db", a->db, "Database file (default $JUMPSWEEP_DB or ./jumpsweep.db)");
  cmd->add_option("--jobs", a->jobs, "Worker threads, 1..1024 (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--shard", a->shard, "Run only shard I of N (I/N, 0-based; auto/N: $SLURM_ARRAY_TASK_ID)");
  cmd->add_flag("--dry-run", a->dry_run, "List what would run and what is cached; write nothing");
  cmd->add_flag("--retry-failed", a->retry_failed, "Rerun failed runs");
  cmd->add_flag("--allow-large", a->allow_large, "Allow sweeps beyond the run limit");
  cmd->add_flag("--no-reuse", a->no_reuse,
                "Do not start runs from the winners of compatible runs already in the database");
  cmd->add_flag("--no-cross-seed", a->no_cross_seed,
                "Skip cross-seeding (replaying every run's winner on the others of its group)");
  cmd->add_option("--cross-seed-passes", a->cross_seed_passes, "Most cross-seeding passes (default 8)")
      ->check(CLI::Range(1, 1000));
  cmd->callback([a, run] { *run = [a] { return RunRun(*a); }; });
}

}  // namespace jumpsweep::cli
