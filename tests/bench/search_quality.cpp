// Search quality per unit of time (not a test: minutes to hours).
//
//   jumpsweep_search_bench best-known [--scale 10] [--seeds 5] [--jobs 2] [--out FILE]
//                                     [--replay RUN.json ...] [--set KEY=VALUE ...] [--cell TEXT]
//     Long runs (scale x the default search.evaluations, several seeds) of
//     the benchmark cells; every winner is also replayed on every other
//     cell (the motion does not depend on the spring), and so is the
//     winner of every `optimize --json` output given with --replay. Writes the best
//     known value of each cell with its free points, so that anyone can
//     check it by simulating them (tests/opt/best_known_test.cpp does).
//     With --cell, only the cells whose name starts with TEXT are run, and the
//     file's other cells are kept as they are. The file's own motions are
//     replayed with the others, so that a cell's best known never falls;
//     `--seeds 0 --replay RUN.json` adds only what those runs found.
//   jumpsweep_search_bench quality [--seeds 5] [--first-seed 0] [--jobs 2] [--best FILE] [--cell TEXT]
//                                  [--set KEY=VALUE ...]
//     Default-budget runs against those values: per cell the median value,
//     its gap to best known, the success rate (feasible and within 1 %),
//     and the median time to reach within 1 %. The runs' seeds are
//     first-seed .. first-seed + seeds - 1 (fresh seeds confirm a choice
//     made on others).
//   jumpsweep_search_bench neighbourhood [--best FILE] [--cell TEXT] [--samples 400] [--set KEY=VALUE ...]
//     How wide the best-known optimum is: per radius r (rad), `samples`
//     motions x* + r N(0, I) around each cell's best-known free points,
//     judged as the global search judges them (its ladder and margins): the
//     fraction feasible, their mean and best value, and how often each rule
//     is what a motion breaks.
//   jumpsweep_search_bench from-best [--best FILE] [--cell TEXT] [--sigma 0.5] [--evaluations 4000]
//                                    [--seed 1] [--set KEY=VALUE ...]
//     CMA-ES (population search.popsize, its stop window
//     search.tol_fun_generations, the search's fitness) started at
//     each cell's best-known free points with step `sigma` (rad): its best
//     feasible value at the search's judge and at the final judge, and why
//     it stopped. Does the search keep an optimum it is given?
//   jumpsweep_search_bench walk [--best FILE] [--cell TEXT] [--step 0.003] [--iterations 200]
//                               [--judge search|final] [--out FILE] [--set KEY=VALUE ...]
//     The ridge walk (engine/opt/ridge_walk.h) from each cell's free points
//     in FILE, on the search's ladder and margins (--judge final: the rows
//     at the final judge's limits on h .. h/8, each step taken only when the
//     final judge, h .. h/64, accepts it): its value, its cost, the
//     final judge's verdict, and the rules binding where it stops (the rows
//     within 1e-3 of their limit). --out writes the end points in FILE's form.
//   jumpsweep_search_bench map --db FILE --sweep NAME [--best FILE]
//     A finished sweep (e.g. a k x theta0 landscape) against the best known:
//     every best-known motion of the file replayed on each of the sweep's
//     runs whose group (crossseed/cross_seed.h: same task, masses, timing,
//     limits, spline layout) is its cell's, judged by that run's final judge.
//     Prints the runs by status, how many runs a replay beats by more than
//     0.1 mm and by more than 1 %, the gaps (stored value / best replay - 1),
//     and on how many of the runs that ended with no feasible row a replay
//     is feasible.
//
// Cells: Table III's three, five cells of Table IV (its four corners, the
// softest and stiffest springs engaged earliest and latest, and k = 10000 at
// -80 deg; Table III's biarticular cell, k = 10000 at -90 deg, is a sixth)
// and Table VIII's two broad jumps (their value is the distance).
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include <chrono>

#include "engine/crossseed/cross_seed.h"
#include "engine/opt/ridge_walk.h"
#include "engine/pipeline/optimize.h"
#include "engine/pipeline/search_score.h"
#include "engine/search/cmaes.h"
#include "engine/spec/motion_judge.h"
#include "engine/store/queries.h"
#include "engine/store/results.h"
#include "engine/store/stored_run.h"
#include "engine/store/sweep_status.h"

using namespace jumpsweep;
using nlohmann::json;

namespace {

struct Cell {
  std::string name;
  json keys;
};

std::vector<Cell> Cells() {
  auto bi = [](double k, double t) {
    return json{{"robot", "biarticular"}, {"spring.stiffness", k}, {"spring.activation_angle_deg", t}};
  };
  return {{"III conventional", {{"robot", "conventional"}}},
          {"III mono k=10000 t0=-90", {{"robot", "monoarticular"}, {"spring.stiffness", 10000}, {"spring.activation_angle_deg", -90}}},
          {"III bi k=10000 t0=-90", bi(10000, -90)},
          {"IV bi k=5000 t0=-70", bi(5000, -70)},
          {"IV bi k=5000 t0=-110", bi(5000, -110)},
          {"IV bi k=10000 t0=-80", bi(10000, -80)},
          {"IV bi k=15000 t0=-70", bi(15000, -70)},
          {"IV bi k=15000 t0=-110", bi(15000, -110)},
          {"VIII broad conventional", {{"task", "broad"}, {"robot", "conventional"}}},
          {"VIII broad bi k=5000 t0=-80",
           {{"task", "broad"}, {"robot", "biarticular"}, {"spring.stiffness", 5000},
            {"spring.activation_angle_deg", -80}}}};
}

bool Selected(const Cell& c, const std::string& only) {
  return c.name.rfind(only, 0) == 0;  // the cells whose name starts with `only`
}

StartRunner Parallel() {
  return [](int n, const std::function<void(int)>& fn) { tbb::parallel_for(0, n, [&](int i) { fn(i); }); };
}

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string Arg(const std::vector<std::string>& a, const std::string& name, const std::string& def) {
  for (size_t i = 0; i + 1 < a.size(); ++i) {
    if (a[i] == name) return a[i + 1];
  }
  return def;
}

// The keys of every --set KEY=VALUE, set on every run besides the cell's.
json SetArguments(const std::vector<std::string>& args) {
  json extra = json::object();
  for (size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i] == "--set") ApplySetArgument(args[i + 1], &extra);
  }
  return extra;
}

// The --best file (default reports/best_known.json); nullopt, with a
// message, when it cannot be read.
std::optional<json> ReadBestKnown(const std::vector<std::string>& args) {
  const std::string path = Arg(args, "--best", "reports/best_known.json");
  std::ifstream in(path);
  if (!in) {
    std::cerr << "cannot read " << path << " (run best-known first)\n";
    return std::nullopt;
  }
  return json::parse(in);
}

int BestKnown(const std::vector<std::string>& args) {
  const int scale = std::stoi(Arg(args, "--scale", "10"));
  const int seeds = std::stoi(Arg(args, "--seeds", "5"));
  const std::string out = Arg(args, "--out", "reports/best_known.json");
  const std::string only = Arg(args, "--cell", "");
  const std::vector<Cell> cells = Cells();
  struct Found {
    double value = -INFINITY;
    std::vector<double> x;
    std::string source;
  };
  struct Winner {
    std::vector<double> x;
    std::string source;
  };
  std::vector<Found> best(cells.size());
  std::vector<std::vector<double>> values(cells.size());
  std::vector<Winner> winners;
  const json extra = SetArguments(args);
  for (size_t c = 0; c < cells.size(); ++c) {
    if (!Selected(cells[c], only)) continue;
    for (int seed = 0; seed < seeds; ++seed) {
      json keys = cells[c].keys;
      keys["seed"] = seed;
      keys["search.evaluations"] = SearchSettings{}.evaluations * scale;
      for (const auto& [k, x] : extra.items()) keys[k] = x;
      const RunSpec spec = ResolveRunSpec(keys);
      const RunResult r = Optimize(spec, Parallel());
      // ok: feasible by the final judge, h .. h/64 (so also when replayed
      // with the run's step at h/8, judged on h/8 .. h/64).
      const bool ok = r.status == RunStatus::kOk;
      const double v = ok ? r.summary.performance : -INFINITY;
      values[c].push_back(v);  // null in the file: infeasible
      std::cerr << cells[c].name << " seed " << seed << ": " << StatusName(r.status) << " "
                << r.summary.performance << " m in " << r.wall_time_s << " s\n";
      if (ok) {
        winners.push_back({r.free_points, cells[c].name + " seed " + std::to_string(seed)});
        if (v > best[c].value) best[c] = {v, r.free_points, winners.back().source};
      }
    }
  }
  // The file's own motions are replayed too, so a best known never falls
  // (`--seeds 0 --replay RUN.json` only adds what those runs found).
  json previous = json::object();
  if (std::ifstream old(out); old) previous = json::parse(old);
  for (const Cell& cell : cells) {
    if (previous.contains(cell.name) && previous[cell.name].contains("free_points") &&
        !previous[cell.name]["free_points"].empty()) {
      winners.push_back({previous[cell.name]["free_points"].get<std::vector<double>>(),
                         "the best known of " + cell.name + " before"});
    }
  }
  for (size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i] != "--replay") continue;
    std::ifstream in(args[i + 1]);
    if (!in) throw std::runtime_error("cannot read " + args[i + 1]);
    const json run = json::parse(in);
    winners.push_back({run.at("free_points").get<std::vector<double>>(),
                       "optimize run " + run.value("run_key", std::string("?")).substr(0, 12)});
  }
  // Cross-replay: every winner on every selected cell, judged by that
  // cell's final judge (the motion does not depend on the spring; a
  // vertical winner replayed on a broad cell is a motion of that cell too).
  for (size_t c = 0; c < cells.size(); ++c) {
    if (!Selected(cells[c], only)) continue;
    const ScoreContext ctx(ResolveRunSpec(cells[c].keys), FinalLadder());
    // Its own previous motion first, so that a tie keeps it.
    std::vector<const Winner*> order;
    for (const Winner& w : winners) {
      if (w.source == "the best known of " + cells[c].name + " before") order.insert(order.begin(), &w);
      else order.push_back(&w);
    }
    for (const Winner* wp : order) {
      const Winner& w = *wp;
      const search::MotionScore s = ScoreMotion(ctx, w.x);
      if (s.feasible && s.performance > best[c].value) {
        best[c] = {s.performance, w.x, "replay of " + w.source};
      }
    }
  }
  // The cells not selected keep what the file says of them.
  json j = only.empty() ? json::object() : previous;
  j["_about"] = "Best known values of the search-quality cells (vertical: jump height; broad: "
                "distance): per cell, the best of its own long runs (found_by: seeds, scale x "
                "the default search.evaluations, the keys set besides the cell's) and of every "
"winner (and of the optimize runs given with --replay) replayed on "
                "it, judged by the final judge on the step ladder h, h/2, ..., h/64. Written by "
                "jumpsweep_search_bench best-known.";
  j.erase("_search_keys");
  j["_model_version"] = kModelVersion;
  for (size_t c = 0; c < cells.size(); ++c) {
    if (!Selected(cells[c], only)) continue;
    if (best[c].source == "replay of the best known of " + cells[c].name + " before") {
      j[cells[c].name] = previous[cells[c].name];  // unbeaten: how it was found stays
      continue;
    }
    j[cells[c].name] = {{"keys", cells[c].keys}, {"value_m", best[c].value},
                        {"free_points", best[c].x}, {"source", best[c].source},
                        {"own_runs_m", values[c]},
                        {"found_by", {{"seeds", seeds}, {"scale", scale}, {"search_keys", extra}}}};
  }
  std::ofstream(out) << j.dump(2) << "\n";
  std::cout << "wrote " << out << "\n";
  return 0;
}

int Quality(const std::vector<std::string>& args) {
  const int seeds = std::stoi(Arg(args, "--seeds", "5"));
  const int first_seed = std::stoi(Arg(args, "--first-seed", "0"));
  const std::optional<json> best_known = ReadBestKnown(args);
  if (!best_known) return 2;
  const json& known = *best_known;
  const json extra = SetArguments(args);
  std::cout << "| cell | best known (m) | median (m) | median gap | success (feasible, within 1 %) | "
               "median time to 1 % (s) | median wall (s) |\n|---|---|---|---|---|---|---|\n";
  const std::string only = Arg(args, "--cell", "");
  for (const Cell& cell : Cells()) {
    if (!Selected(cell, only)) continue;
    const double bk = known.at(cell.name).at("value_m").get<double>();
    std::vector<double> v, t1, wall;
    int success = 0;
    for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
      json keys = cell.keys;
      keys["seed"] = seed;
      for (const auto& [k, x] : extra.items()) keys[k] = x;
      const RunResult r = Optimize(ResolveRunSpec(keys), Parallel());
      const double value = r.status == RunStatus::kOk ? r.summary.performance : -INFINITY;
      v.push_back(value);
      wall.push_back(r.wall_time_s);
      double reach = INFINITY;
      for (const auto& p : r.search_progress) {
        if (p[2] >= 0.99 * bk) {
          reach = p[1];
          break;
        }
      }
      if (!std::isfinite(reach) && value >= 0.99 * bk) reach = r.wall_time_s;  // reached by the polish
      t1.push_back(reach);
      success += value >= 0.99 * bk;
      std::cerr << cell.name << " seed " << seed << ": " << value << " m, " << r.wall_time_s
                << " s\n";
    }
    const double med = Median(v);
    std::cout << std::fixed << std::setprecision(4) << "| " << cell.name << " | " << bk << " | " << med
              << " | " << std::setprecision(1) << (med / bk - 1) * 100 << " % | " << success << "/"
              << seeds << " | " << std::setprecision(1) << Median(t1) << " | " << Median(wall)
              << " |\n" << std::flush;
  }
  return 0;
}

int Neighbourhood(const std::vector<std::string>& args) {
  const int samples = std::stoi(Arg(args, "--samples", "400"));
  const std::optional<json> best_known = ReadBestKnown(args);
  if (!best_known) return 2;
  const json& known = *best_known;
  const json extra = SetArguments(args);
  const std::string only = Arg(args, "--cell", "");
  std::cout << "| cell | r (rad) | feasible | mean (m) | best (m) | rules broken (motions) |\n"
               "|---|---|---|---|---|---|\n";
  for (const Cell& cell : Cells()) {
    if (!Selected(cell, only)) continue;
    json keys = cell.keys;
    for (const auto& [k, x] : extra.items()) keys[k] = x;
    const RunSpec spec = ResolveRunSpec(keys);
    const ScoreContext context(spec);
    const std::vector<double> best = known.at(cell.name).at("free_points");
    for (const double r : {0.001, 0.003, 0.01, 0.03, 0.1}) {
      std::vector<std::vector<double>> xs(samples, best);
      search::Rng rng(20261224);
      for (auto& x : xs) {
        for (double& v : x) v += r * rng.Normal();
      }
      std::vector<MotionVerdict> verdicts(samples);
      tbb::parallel_for(0, samples, [&](int k) {
        const SplitPoint p = Split(context, xs[k]);
        verdicts[k] = context.judge(p.motion.data(), p.design, /*describe=*/true);
      });
      int feasible = 0;
      double sum = 0, top = -INFINITY;
      std::map<std::string, int> broken;  // a rule's words before its first number
      for (const MotionVerdict& v : verdicts) {
        if (v.feasible) {
          ++feasible;
          sum += v.performance;
          top = std::max(top, v.performance);
        }
        std::set<std::string> rules;
        for (const std::string& text : v.violations) {
          // "at h/8: ankle torque 20.2 N m exceeds ...": the words after the step.
          const size_t step = text.find(": ");
          std::string rule = text.substr(step == std::string::npos ? 0 : step + 2);
          rule = rule.substr(0, rule.find_first_of("0123456789<>"));
          while (!rule.empty() && rule.back() == ' ') rule.pop_back();
          rules.insert(rule);
        }
        for (const std::string& rule : rules) ++broken[rule];
      }
      std::cout << std::fixed << "| " << cell.name << " | " << std::setprecision(3) << r << " | "
                << feasible << "/" << samples << " | " << std::setprecision(4)
                << (feasible ? sum / feasible : NAN) << " | " << top << " | ";
      for (const auto& [rule, n] : broken) std::cout << rule << " " << n << "; ";
      std::cout << "|\n" << std::flush;
    }
  }
  return 0;
}

int FromBest(const std::vector<std::string>& args) {
  const double sigma = std::stod(Arg(args, "--sigma", "0.5"));
  const int budget = std::stoi(Arg(args, "--evaluations", "4000"));
  const uint64_t seed = std::stoull(Arg(args, "--seed", "1"));
  const std::optional<json> best_known = ReadBestKnown(args);
  if (!best_known) return 2;
  const json& known = *best_known;
  const json extra = SetArguments(args);
  const std::string only = Arg(args, "--cell", "");
  for (const Cell& cell : Cells()) {
    if (!Selected(cell, only)) continue;
    json keys = cell.keys;
    for (const auto& [k, x] : extra.items()) keys[k] = x;
    const RunSpec spec = ResolveRunSpec(keys);
    const ScoreContext context(spec), final_judge(spec, FinalLadder());
    const std::vector<double> start = known.at(cell.name).at("free_points");
    search::CmaesOptions options;
    options.lambda = spec.search.popsize;
    options.tol_fun_generations = spec.search.tol_fun_generations;
    search::Cmaes es(Eigen::Map<const Eigen::VectorXd>(start.data(), start.size()), sigma, seed, options);
    std::vector<double> fitness(es.lambda()), best_x;
    std::vector<search::MotionScore> scores(es.lambda());
    double best = -INFINITY;
    int evaluations = 0;
    while (es.stop() == search::SearchStop::kNone && evaluations + es.lambda() <= budget) {
      const auto& pop = es.Ask();
      tbb::parallel_for(0, es.lambda(), [&](int k) {
        scores[k] = ScoreMotion(context, std::vector<double>(pop[k].data(), pop[k].data() + pop[k].size()));
      });
      for (int k = 0; k < es.lambda(); ++k) {
        fitness[k] = scores[k].fitness;
        if (scores[k].feasible && scores[k].performance > best) {
          best = scores[k].performance;
          best_x.assign(pop[k].data(), pop[k].data() + pop[k].size());
        }
      }
      es.Tell(fitness);
      evaluations += es.lambda();
    }
    const search::MotionScore final_score =
        best_x.empty() ? search::MotionScore{} : ScoreMotion(final_judge, best_x);
    std::cout << std::fixed << std::setprecision(4) << cell.name << ": sigma " << sigma
              << " rad, from " << known.at(cell.name).at("value_m").get<double>()
              << " m: best feasible " << best << " m after " << evaluations << " evaluations ("
              << (es.stop() == search::SearchStop::kNone ? "budget" : search::SearchStopName(es.stop()))
              << "); final judge: " << (final_score.feasible ? "feasible" : "infeasible") << "\n";
  }
  return 0;
}

// The ridge walk (engine/opt/ridge_walk.h) from each cell's --best free
// points on the search's rules: its value by the search's judge and by the
// final judge, its cost, and the rules binding where it stops.
int Walk(const std::vector<std::string>& args) {
  const std::optional<json> best_known = ReadBestKnown(args);
  if (!best_known) return 2;
  const json& known = *best_known;
  const json extra = SetArguments(args);
  const std::string only = Arg(args, "--cell", "");
  RidgeWalkOptions options;
  options.initial_step = std::stod(Arg(args, "--step", "0.003"));
  options.max_iterations = std::stoi(Arg(args, "--iterations", "200"));
  json out = json::object();
  for (const Cell& cell : Cells()) {
    if (!Selected(cell, only) || !known.contains(cell.name)) continue;
    json keys = cell.keys;
    for (const auto& [k, x] : extra.items()) keys[k] = x;
    const RunSpec spec = ResolveRunSpec(keys);
    const ScoreContext search_judge(spec), final_judge(spec, FinalLadder());
    // --judge final: rows at the final judge's limits on h .. h/8, steps
    // taken only when the final judge (h .. h/64) accepts them.
    const bool final = Arg(args, "--judge", "search") == "final";
    const ScoreContext& context = final ? final_judge : search_judge;
    const MotionJudge rules = final ? MotionJudge(spec, FullLadder())
                                    : MotionJudge(spec, SearchLadder(spec), INFINITY, SearchMargins(spec));
    const std::vector<double> start = known.at(cell.name).at("free_points");
    const search::MotionScore s0 = ScoreMotion(context, start);
    std::cout << std::fixed << std::setprecision(5) << cell.name << ": from "
              << known.at(cell.name).at("value_m").get<double>() << " m, by the " << (final ? "final" : "search's")
              << " judge "
              << (s0.feasible ? "feasible, " : "infeasible, ") << s0.performance << " m\n" << std::flush;
    if (!s0.feasible) continue;
    const auto t0 = std::chrono::steady_clock::now();
    const RidgeJudge judge = [&](const std::vector<double>& x) -> std::optional<double> {
      const search::MotionScore s = ScoreMotion(context, x);
      return s.feasible ? std::optional<double>(s.performance) : std::nullopt;
    };
    const RidgeWalkResult r = WalkRidge(rules.model(), rules.ladder(), rules.limits(), context.box.lower,
                                        context.box.upper, start, s0.performance, judge, options);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const search::MotionScore fin = ScoreMotion(final_judge, r.x);
    std::cout << "  walk: " << r.value << " m (" << std::showpos << 100 * (r.value / s0.performance - 1)
              << std::noshowpos << " %) after " << r.iterations << " linearizations, " << r.accepted
              << " steps taken of " << r.judged << ", " << std::setprecision(2) << secs << " s ("
              << r.stop << "); final judge " << (fin.feasible ? "feasible, " : "infeasible, ")
              << std::setprecision(5) << fin.performance << " m\n  binding:";
    for (const std::string& b : r.binding) std::cout << " " << b << ";";
    std::cout << "\n" << std::flush;
    out[cell.name] = {{"value_m", fin.performance}, {"free_points", r.x}};
  }
  const std::string path = Arg(args, "--out", "");
  if (!path.empty()) std::ofstream(path) << out.dump(1) << "\n";
  return 0;
}

int Map(const std::vector<std::string>& args) {
  const std::string db_path = Arg(args, "--db", ""), sweep = Arg(args, "--sweep", "");
  if (db_path.empty() || sweep.empty()) {
    std::cerr << "map needs --db FILE and --sweep NAME\n";
    return 2;
  }
  const std::optional<json> best_known = ReadBestKnown(args);
  if (!best_known) return 2;
  store::Store db = store::Store::Open(db_path, /*read_only=*/true);
  const store::SweepStatus status = store::SweepStatuses(db, sweep).at(0);
  std::cout << "sweep " << sweep << ": " << status.total << " runs;";
  for (const auto& [name, n] : status.counts) std::cout << " " << name << " " << n;
  std::cout << "; " << std::fixed << std::setprecision(1) << status.wall_time_s / 60
            << " min of run wall time in all\n";
  // The best-known motions by group.
  std::map<std::string, std::vector<std::pair<std::string, std::vector<double>>>> motions;
  for (const Cell& cell : Cells()) {
    if (!best_known->contains(cell.name)) continue;
    const json& entry = best_known->at(cell.name);
    if (!entry.contains("free_points") || entry["free_points"].empty()) continue;
    motions[crossseed::GroupKey(CanonicalJson(ResolveRunSpec(cell.keys)))].push_back(
        {cell.name, entry["free_points"].get<std::vector<double>>()});
  }
  const std::vector<std::string> keys = store::SweepKeysIn(db.db(), sweep);
  const std::set<std::string> in_sweep(keys.begin(), keys.end());
  std::vector<store::StoredWinner> runs;
  for (store::StoredWinner& w : store::Results(db).OkWinners()) {
    if (in_sweep.count(w.key)) runs.push_back(std::move(w));
  }
  // The best feasible best-known replay on a run's spec (-inf: none), and whose.
  const auto best_replay = [&](const std::string& spec_json, std::string* name) {
    const RunSpec spec = ResolveRunSpec(json::parse(spec_json));
    const auto it = motions.find(crossseed::GroupKey(CanonicalJson(spec)));
    double best = -INFINITY;
    if (it == motions.end()) return best;
    const ScoreContext judge(spec, FinalLadder());
    for (const auto& [cell, x] : it->second) {
      const search::MotionScore s = ScoreMotion(judge, x);
      if (s.feasible && s.performance > best) best = s.performance, *name = cell;
    }
    return best;
  };
  std::vector<double> replay(runs.size());
  std::vector<std::string> from(runs.size());
  tbb::parallel_for(0, static_cast<int>(runs.size()),
                    [&](int i) { replay[i] = best_replay(runs[i].spec_json, &from[i]); });
  int replayed = 0, beaten = 0, beaten_1pc = 0;
  std::vector<double> gaps;  // stored / best replay - 1
  int worst = -1;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!std::isfinite(replay[i])) continue;
    ++replayed;
    const double gap = runs[i].performance / replay[i] - 1;
    gaps.push_back(gap);
    beaten += runs[i].performance < replay[i] - 1e-4;
    beaten_1pc += gap < -0.01;
    if (worst < 0 || runs[i].performance / replay[i] < runs[worst].performance / replay[worst]) worst = i;
  }
  std::cout << runs.size() << " ok runs; a best-known motion is feasible on " << replayed << " of them; it beats "
            << beaten << " by more than 0.1 mm and " << beaten_1pc << " by more than 1 %";
  if (worst >= 0) {
    std::cout << std::setprecision(2) << "; gap median " << Median(gaps) * 100 << " %, worst "
              << (runs[worst].performance / replay[worst] - 1) * 100 << " % (run "
              << runs[worst].key.substr(0, 12) << ", " << std::setprecision(4) << runs[worst].performance
              << " m, the replay of " << from[worst] << "'s)";
  }
  std::cout << "\n";
  // The runs that ended with no feasible row: is a best-known motion feasible there?
  const store::Queries queries(db);
  std::vector<std::string> none;
  for (const auto& row : queries.Query(sweep, {"status = infeasible"}, {"key"}).rows) {
    none.push_back(store::ValueToString(row[0]));
  }
  std::vector<double> rescue(none.size());
  std::vector<std::string> unused(none.size());
  tbb::parallel_for(0, static_cast<int>(none.size()),
                    [&](int i) { rescue[i] = best_replay(*queries.SpecJson(none[i]), &unused[i]); });
  std::vector<double> feasible_there;
  for (double r : rescue) {
    if (std::isfinite(r)) feasible_there.push_back(r);
  }
  std::cout << none.size() << " runs ended with no feasible row; a best-known motion is feasible on "
            << feasible_there.size() << " of them";
  if (!feasible_there.empty()) std::cout << std::setprecision(4) << " (median " << Median(feasible_there) << " m)";
  std::cout << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  const int jobs = std::stoi(Arg(args, "--jobs", "2"));
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, jobs);
  if (!args.empty() && args[0] == "best-known") return BestKnown(args);
  if (!args.empty() && args[0] == "quality") return Quality(args);
  if (!args.empty() && args[0] == "neighbourhood") return Neighbourhood(args);
  if (!args.empty() && args[0] == "from-best") return FromBest(args);
  if (!args.empty() && args[0] == "walk") return Walk(args);
  if (!args.empty() && args[0] == "map") return Map(args);
  std::cerr << "usage: jumpsweep_search_bench best-known|quality|neighbourhood|from-best|map [options] (see the source's header)\n";
  return 2;
}
