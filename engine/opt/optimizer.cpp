#include "engine/opt/optimizer.h"

#include "engine/common/check.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "engine/opt/jump_cost.h"
#include "engine/spec/design.h"
#include "engine/spec/motion_judge.h"
#include "engine/spec/robust.h"
#include "engine/spec/run_motion.h"
#include "engine/search/global_search.h"
#include "engine/search/initial_guess.h"
#include "engine/sim/simulate_double.h"
#include "engine/sim/simulate_jet.h"
#include "engine/sim/timeseries.h"

namespace jumpsweep {
namespace {

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string GuessName(int index) {
  const std::string base = InitialGuessName(static_cast<InitialGuess>(index % 3));
  return index < 3 ? base : "perturbed:" + base;
}

std::string JoinViolations(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : "; ") + x;
  return s;
}

ceres::CostFunction* MakeCostFunction(const JumpCost* cost) {
  auto* f = new ceres::DynamicAutoDiffCostFunction<JumpCost, kJetStride>(
      const_cast<JumpCost*>(cost), ceres::DO_NOT_TAKE_OWNERSHIP);
  f->AddParameterBlock(cost->layout().num_params);
  f->SetNumResiduals(cost->layout().num_residuals);
  return f;
}

// 0.5 |r|^2 at x, or nullopt when the simulation fails.
std::optional<double> CostAt(const JumpCost& cost, const std::vector<double>& x) {
  std::unique_ptr<ceres::CostFunction> f(MakeCostFunction(&cost));
  std::vector<double> r(cost.layout().num_residuals);
  const double* params[] = {x.data()};
  if (!f->Evaluate(params, r.data(), nullptr)) return std::nullopt;
  double c = 0;
  for (double ri : r) c += 0.5 * ri * ri;
  return c;
}

// The penalty weights (all but performance) times `scale`.
Weights ScalePenalties(Weights w, double scale) {
  for (double* x : {&w.torque, &w.velocity, &w.posture, &w.rate, &w.drift, &w.height, &w.touchdown}) {
    *x *= scale;
  }
  return w;
}

// Levenberg-Marquardt, dense QR, one thread, silent.
ceres::Solver::Options SolverOptions(const SolverSettings& s, int max_iterations) {
  ceres::Solver::Options opt;
  opt.minimizer_type = ceres::TRUST_REGION;
  opt.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  opt.linear_solver_type = ceres::DENSE_QR;
  opt.num_threads = 1;
  opt.max_num_iterations = max_iterations;
  opt.function_tolerance = s.function_tolerance;
  opt.gradient_tolerance = s.gradient_tolerance;
  opt.parameter_tolerance = s.parameter_tolerance;
  opt.logging_type = ceres::SILENT;
  opt.minimizer_progress_to_stdout = false;
  return opt;
}

// Keeps the point after every successful LM step: with
// update_state_every_iteration, Ceres has written it into the parameter
// block when the callback runs.
class PathRecorder : public ceres::IterationCallback {
 public:
  PathRecorder(const std::vector<double>* x, std::vector<std::vector<double>>* path)
      : x_(x), path_(path) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& it) override {
    if (it.iteration > 0 && it.step_is_successful) path_->push_back(*x_);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const std::vector<double>* x_;
  std::vector<std::vector<double>>* path_;
};

// LM iterates judged, newest first, when the LM's last point fails the final
// judge: at most this many (each costs up to 127 simulations at h).
constexpr int kWalkBack = 8;

// Projects x onto the joint box (the simulated motion is that of the
// projected point, see jump_cost.h).
void ClampToJointBox(const RunSpec& spec, std::vector<double>* x) {
  const int F = spec.sim.layout.num_free;
  const auto &lo = kJointLower, &hi = kJointUpper;
  for (int i = 0; i < 3 * F; ++i) (*x)[i] = std::clamp((*x)[i], lo[i / F], hi[i / F]);
}

}  // namespace

uint64_t StartSeed(const RunSpec& spec) {
  nlohmann::json j = CanonicalJson(spec);
  j.erase("starts");
  const std::string text = j.dump();
  uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bit
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h ^ static_cast<uint64_t>(spec.seed);
}

namespace {

// Judges s->free_points (already clamped) by the §7 judge on the judge's
// ladder, the final one h .. h/64 for every row (MODEL.md §7; for a robust
// run, under every scenario too). `model`
// overrides the judge's nominal model (co-design: the row's designed model).
// A row whose simulation at h fails is `failed`; one that fails only at a
// finer step is infeasible by the rule "every LCP solved".
void JudgeFinalPoint(const MotionJudge& judge, const RobotModel* model, StartResult* s) {
  const MotionVerdict v = judge.Judge(s->free_points, /*describe=*/true, model);
  const MotionSummary& at_h = v.nominal.steps.front();
  s->lcp_fallbacks = v.nominal.lcp_fallbacks;
  s->performance = v.performance;
  s->jump_height_m = at_h.jump_height_m;
  s->jump_distance_m = at_h.jump_distance_m;
  s->feasible = v.feasible;
  s->violation = v.violation;
  if (!v.worst_scenario.empty()) {
    s->nominal_performance = v.nominal_performance;
    s->worst_scenario = v.worst_scenario;
  }
  if (!v.nominal.simulated_at_h) {
    s->status = RunStatus::kFailed;
    s->error = v.nominal.error;
    return;
  }
  s->status = s->feasible ? RunStatus::kOk : RunStatus::kInfeasible;
  s->error = JoinViolations(v.violations);
}

// When s's point fails the final judge: the first of `fallbacks` (newest
// first) that the final judge accepts becomes the row, and `why(i)` is
// appended to its message. Candidates are screened by a judge that stops at
// the first step with a violation (most fail at h: one simulation instead
// of the ladder's 127). Returns whether one was accepted.
bool FallBack(const RunSpec& spec, const MotionJudge& judge,
              const std::vector<const std::vector<double>*>& fallbacks,
              const std::function<std::string(int)>& why, StartResult* s) {
  const MotionJudge screen(spec, FinalLadder(), /*stop_above=*/0.0);
  for (size_t i = 0; i < fallbacks.size(); ++i) {
    std::vector<double> y = *fallbacks[i];
    ClampToJointBox(spec, &y);
    if (!screen.Judge(y, /*describe=*/false).feasible) continue;
    StartResult back = *s;
    back.free_points = y;
    JudgeFinalPoint(judge, nullptr, &back);
    if (back.status != RunStatus::kOk) continue;
    back.message = (s->message.empty() ? "" : s->message + "; ") + "its last point fails the final judge (" +
                   s->error.substr(0, 160) + "...); the row is " + why(static_cast<int>(i));
    *s = std::move(back);
    return true;
  }
  return false;
}

}  // namespace

JumpCostParams JumpCostParamsOf(const RunSpec& spec) {
  JumpCostParams p;
  p.task = spec.task;
  p.sim = spec.sim;
  p.weights = spec.weights;
  // The LM solves at h only: its limits carry the search margin, so that a
  // point riding them at h is still within the judge's at h/2 .. h/8
  // (MODEL.md §6, §8).
  const double f = 1.0 - spec.search.margin;
  p.motors = spec.motors.Scaled(f);
  p.velocity_limit_radps = f * spec.velocity_limit_radps;
  p.velocity_on = spec.velocity_on;
  p.touchdown_speed_mps = f * spec.touchdown_speed_mps;
  p.touchdown_zone_m = spec.touchdown_zone_m / f;
  return p;
}

StartResult LocalSolve(const RunSpec& spec, std::vector<double> x, StartResult s, int stages) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const RobotModel model = spec.Model();
    const JointSplines splines = MakeJointSplines(spec.sim);
    // The start's cost in the spec's own weights (0 if it does not simulate).
    s.initial_cost = CostAt(JumpCost(JumpCostParamsOf(spec), model, splines), x).value_or(0.0);
    // Penalty continuation: stage i of S solves with the penalty weights
    // scaled by 10^(i - S + 1), from the previous stage's point, so the last
    // stage is the spec's own problem. Each stage gets an equal share of
    // max_iterations, the last what is left.
    s.iterations = 0;
    ceres::TerminationType termination = ceres::CONVERGENCE;
    // The LM's path: the start, then every accepted step of every stage.
    std::vector<std::vector<double>> path{x};
    PathRecorder recorder(&x, &path);
    for (int stage = 0; stage < stages; ++stage) {
      JumpCostParams staged = JumpCostParamsOf(spec);
      staged.weights = ScalePenalties(spec.weights, std::pow(10.0, stage - stages + 1));
      const JumpCost cost(staged, model, splines);
      ceres::Problem::Options popt;
      popt.cost_function_ownership = ceres::TAKE_OWNERSHIP;
      ceres::Problem problem(popt);
      problem.AddResidualBlock(MakeCostFunction(&cost), nullptr, x.data());
      const int budget = stage == stages - 1
                             ? std::max(spec.solver.max_iterations - s.iterations, 0)
                             : spec.solver.max_iterations / stages;
      ceres::Solver::Summary summary;
      ceres::Solver::Options options = SolverOptions(spec.solver, budget);
      options.update_state_every_iteration = true;
      options.callbacks.push_back(&recorder);
      ceres::Solve(options, &problem, &summary);
      // Debugging aid (optimize --ceres-report): Ceres' full report per stage.
      if (spec.solver.print_ceres_report) {
        std::cerr << "start " << s.index << " stage " << stage << "\n" << summary.FullReport() << "\n";
      }
      s.final_cost = summary.final_cost;
      s.iterations += std::max(static_cast<int>(summary.iterations.size()) - 1, 0);
      termination = summary.termination_type;
      s.termination = ceres::TerminationTypeToString(termination);
      s.message = summary.message;
      if (termination == ceres::FAILURE) break;
    }
    s.evaluations = s.iterations + 1;
    ClampToJointBox(spec, &x);
    s.free_points = x;
    const MotionJudge judge(spec, FinalLadder());
    JudgeFinalPoint(judge, nullptr, &s);
    // The LM sees the rules at h only (and some not at all), so its last
    // point can fail the final judge while an earlier point of its path
    // passes: the row is then the newest iterate the final judge accepts
    // (kWalkBack of them judged, spread over the path, the start last).
    if (s.status == RunStatus::kInfeasible && termination != ceres::FAILURE && path.size() > 1) {
      const int n = static_cast<int>(path.size()) - 1;  // path[n] is the last point
      const int tries = std::min(kWalkBack, n);
      std::vector<const std::vector<double>*> back;
      std::vector<int> index;
      for (int t = 1; t <= tries; ++t) {
        index.push_back(n - (t * n + tries - 1) / tries);  // n - 1 ... 0, evenly
        back.push_back(&path[index.back()]);
      }
      FallBack(spec, judge, back, [&](int i) {
        return "LM iterate " + std::to_string(index[i]) + " of " + std::to_string(n) +
               ", the newest it accepts";
      }, &s);
    }
    if (termination == ceres::FAILURE) {
      // The functor reports a failed simulation to Ceres only as `false`;
      // the re-simulation above gave the reason.
      s.error = "Ceres: " + s.message + (s.status == RunStatus::kFailed ? "; simulation: " + s.error : "");
      s.status = RunStatus::kFailed;
    }
  } catch (const std::exception& e) {
    s.status = RunStatus::kFailed;
    s.error = std::string("exception: ") + e.what();
  }
  s.wall_time_s = Seconds(t0);
  return s;
}

StartResult OptimizeStart(const RunSpec& spec, int index) {
  StartResult s;
  s.index = index;
  s.origin = "local";
  s.guess = GuessName(index);
  std::vector<double> x;
  if (index == 0 && spec.free_points) {
    x = *spec.free_points;
    s.guess = "free_points";
  } else {
    x = MakeStart(index, StartSeed(spec), kStartPerturbationRad, spec.sim.layout, spec.sim.q_start,
                  spec.sim.q_final);
  }
  return LocalSolve(spec, std::move(x), std::move(s), spec.solver.continuation_stages);
}

StartResult PolishCandidate(const RunSpec& spec, const std::vector<double>& x, int index,
                            const std::string& what, const std::vector<double>& design) {
  StartResult s;
  s.index = index;
  s.origin = "polish";
  s.guess = "polish of " + what;
  if (!spec.design.empty()) {
    const RunSpec designed = DesignedSpec(spec, design.empty() ? NominalDesign(spec) : design);
    StartResult p = LocalSolve(designed, x, std::move(s), 1);
    p.design = DesignValues(spec, designed);
    return p;
  }
  // One stage: the candidate is already near feasible; a relaxed first
  // stage would walk it away from the limits it rides.
  return LocalSolve(spec, x, std::move(s), 1);
}

StartResult ReplayCandidate(const RunSpec& spec, const std::vector<double>& x, int index,
                            const std::vector<double>& design) {
  StartResult s;
  s.index = index;
  s.free_points = x;
  try {
    const RunSpec designed =
        spec.design.empty() ? spec
                            : DesignedSpec(spec, design.empty() ? NominalDesign(spec) : design);
    if (!spec.design.empty()) s.design = DesignValues(spec, designed);
    JudgeFinalPoint(MotionJudge(designed, FinalLadder()), nullptr, &s);
  } catch (const std::exception& e) {
    s.status = RunStatus::kFailed;
    s.error = std::string("exception: ") + e.what();
  }
  return s;
}

RunSpec RowSpec(const RunSpec& spec, const StartResult& row) {
  if (spec.design.empty()) return spec;
  return row.design.empty() ? DesignedSpec(spec, NominalDesign(spec)) : ApplyDesignValues(spec, row.design);
}

RunResult CombineStarts(const RunSpec& spec, std::vector<StartResult> starts) {
  RunResult r;
  int best_ok = -1, best_any = -1;
  for (const auto& s : starts) {
    // The winner is looked up by index: row i must be start i.
    JS_CHECK(s.index == &s - starts.data(), "start row " + std::to_string(&s - starts.data()) +
                                                " holds index " + std::to_string(s.index));
    if (s.status == RunStatus::kOk && (best_ok < 0 || s.performance > starts[best_ok].performance)) {
      best_ok = s.index;
    }
    if (s.status != RunStatus::kFailed && (best_any < 0 || s.violation < starts[best_any].violation)) {
      best_any = s.index;
    }
  }
  r.starts = std::move(starts);
  if (best_ok >= 0) {
    r.status = RunStatus::kOk;
    r.best_start = best_ok;
  } else if (best_any >= 0) {
    r.status = RunStatus::kInfeasible;
    r.best_start = best_any;
    r.error = "no feasible start; closest (start " + std::to_string(best_any) +
              "): " + r.starts[best_any].error;
  } else {
    r.status = RunStatus::kFailed;
    r.error = r.starts.empty() ? "no starts" : "every start failed; start 0: " + r.starts[0].error;
    return r;
  }
  FillWinner(spec, &r);
  return r;
}

void FillWinner(const RunSpec& spec, RunResult* r) {
  const StartResult& best = r->starts.at(r->best_start);
  r->free_points = best.free_points;
  r->design = best.design;
  r->objective = best.final_cost;
  r->worst_scenario = best.worst_scenario;
  r->robust_performance = best.worst_scenario.empty() ? std::numeric_limits<double>::quiet_NaN()
                                                      : best.performance;
  const RunSpec winner = RowSpec(spec, best);
  const MotionVerdict v = MotionJudge(winner, FinalLadder()).Judge(best.free_points);
  r->ladder = v.nominal;
  r->converged = v.feasible;
  r->summary = v.nominal.steps.front();  // the nominal model's, at h
  r->samples = TimeSeriesRows(SimulateMotion(winner, best.free_points));
}

RunResult Optimize(const RunSpec& spec, const StartRunner& for_each_start,
                   const std::vector<StoredStart>& stored) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto run = [&](int n, const std::function<void(int)>& fn) {
    if (for_each_start) {
      for_each_start(n, fn);
    } else {
      for (int i = 0; i < n; ++i) fn(i);
    }
  };
  std::vector<StartResult> starts;
  // 1. Global stage: restarted CMA-ES, each restart one row.
  search::GlobalSearchResult global;
  if (spec.search.evaluations > 0) {
    const search::ScoreContext context(spec);
    global = search::GlobalSearch(spec, context, StartSeed(spec), run);
    const MotionJudge judge(spec, FinalLadder());  // the final judge: h .. h/64
    for (const auto& r : global.restarts) {  // judged with the context's model and splines
      StartResult s;
      s.index = static_cast<int>(starts.size());
      s.origin = "global";
      s.guess = "cmaes restart " + std::to_string(r.restart) + " (lambda " +
                std::to_string(r.lambda) + ", from " + r.start + ")";
      s.evaluations = r.evaluations;
      s.iterations = r.generations;
      s.termination = r.stop;
      if (r.verified > 0) {
        s.termination += "; final judge: " + std::to_string(r.verified) + " verified, " +
                         std::to_string(r.rejected) + " rejected";
      }
      s.wall_time_s = r.wall_time_s;
      if (spec.design.empty()) {
        s.free_points = r.best.x;
        JudgeFinalPoint(judge, nullptr, &s);
        // The search saw h and h/8; the restart's earlier bests are the
        // fallbacks when its best fails at a step it did not see.
        if (s.status == RunStatus::kInfeasible && !r.history.empty()) {
          std::vector<const std::vector<double>*> back;
          for (auto it = r.history.rbegin(); it != r.history.rend(); ++it) back.push_back(&it->x);
          FallBack(spec, judge, back, [&](int i) {
            return "the restart's best " + std::to_string(i + 1) + " improvement(s) before its last, "
                   "the newest it accepts";
          }, &s);
        }
      } else {  // judged at the candidate's own design
        const search::SplitPoint p = search::Split(context, r.best.x);
        const RunSpec designed = DesignedSpec(spec, p.design);
        s.free_points = p.motion;
        s.design = DesignValues(spec, designed);
        const RobotModel model = designed.Model();
        JudgeFinalPoint(judge, &model, &s);
      }
      starts.push_back(std::move(s));
    }
  }
  // 2. Local starts and the polish of the best distinct global candidates,
  // all independent, in parallel.
  const int first_local = static_cast<int>(starts.size());
  std::vector<std::function<StartResult(int)>> jobs;
  // Co-design: the local starts sit at the nominal design.
  const RunSpec local = spec.design.empty() ? spec : DesignedSpec(spec, NominalDesign(spec));
  for (int i = 0; i < spec.starts; ++i) {
    jobs.push_back([&spec, &local, i](int index) {
      StartResult s = OptimizeStart(local, i);
      s.index = index;
      if (!spec.design.empty()) s.design = DesignValues(spec, local);
      return s;
    });
  }
  const search::ScoreContext split_context(spec);
  for (const search::RestartRecord* r : search::DistinctBest(global, spec.search.polish)) {
    jobs.push_back([&spec, &split_context, r](int index) {  // global rows are 0.. in restart order
      const std::string what = "start " + std::to_string(r->restart);
      if (spec.design.empty()) return PolishCandidate(spec, r->best.x, index, what);
      const search::SplitPoint p = search::Split(split_context, r->best.x);
      return PolishCandidate(spec, p.motion, index, what, p.design);
    });
  }
  starts.resize(first_local + jobs.size());
  run(static_cast<int>(jobs.size()), [&](int j) { starts[first_local + j] = jobs[j](first_local + j); });
  // 3. Stored motions, after the run's own search (whose rows are a function
  // of its spec alone, whatever the database held): each replayed as it
  // is and judged by this run's final judge, the best feasible polished.
  std::vector<StartResult> replays(stored.size());
  run(static_cast<int>(stored.size()), [&](int i) {
    const int layout_size = 3 * spec.sim.layout.num_free;
    StartResult& s = replays[i];
    if (static_cast<int>(stored[i].free_points.size()) != layout_size) {
      s.status = RunStatus::kFailed;
      s.error = "stored motion has " + std::to_string(stored[i].free_points.size()) +
                " control points, the run's layout " + std::to_string(layout_size);
    } else {
      const auto t_replay = std::chrono::steady_clock::now();
      s = ReplayCandidate(spec, stored[i].free_points, 0);
      s.wall_time_s = Seconds(t_replay);
    }
  });
  std::vector<int> feasible_replays;
  for (size_t i = 0; i < stored.size(); ++i) {
    StartResult& s = replays[i];
    s.index = static_cast<int>(starts.size());
    s.origin = "stored";
    s.guess = "replay of " + stored[i].run_key.substr(0, 12);
    s.donor_key = stored[i].run_key;
    if (s.status == RunStatus::kOk) feasible_replays.push_back(static_cast<int>(i));
    starts.push_back(s);
  }
  // Best first; ties by the order they were offered in: deterministic.
  std::stable_sort(feasible_replays.begin(), feasible_replays.end(), [&](int a, int b) {
    return replays[a].performance > replays[b].performance;
  });
  if (static_cast<int>(feasible_replays.size()) > kStoredPolish) feasible_replays.resize(kStoredPolish);
  const int first_polish = static_cast<int>(starts.size());
  starts.resize(first_polish + feasible_replays.size());
  run(static_cast<int>(feasible_replays.size()), [&](int j) {
    const StoredStart& d = stored[feasible_replays[j]];
    StartResult s = PolishCandidate(spec, d.free_points, first_polish + j, "replay of " + d.run_key.substr(0, 12));
    s.origin = "stored";
    s.donor_key = d.run_key;
    starts[first_polish + j] = std::move(s);
  });
  RunResult r = CombineStarts(spec, std::move(starts));
  for (const auto& p : global.progress) {
    r.search_progress.push_back({static_cast<double>(p.evaluations), p.wall_time_s, p.performance});
  }
  r.wall_time_s = Seconds(t0);
  return r;
}

GradientCheck CheckGradient(const RunSpec& spec, const std::vector<double>& x, double step) {
  const RobotModel model = spec.Model();
  const JointSplines splines = MakeJointSplines(spec.sim);
  const JumpCostParams cost_params = JumpCostParamsOf(spec);
  const JumpCost cost(cost_params, model, splines);
  std::unique_ptr<ceres::CostFunction> f(MakeCostFunction(&cost));
  const int n = cost.layout().num_params, m = cost.layout().num_residuals;
  std::vector<double> r(m), J(static_cast<size_t>(m) * n);
  const double* params[] = {x.data()};
  double* jac[] = {J.data()};
  GradientCheck g;
  g.relative_error.assign(n, std::numeric_limits<double>::quiet_NaN());
  if (!f->Evaluate(params, r.data(), jac)) {
    g.max_relative_error = std::numeric_limits<double>::infinity();
    return g;
  }
  auto signature = [&](const std::vector<double>& p) {
    const Trajectory<double> tr = SimulateMotion(model, spec.sim, splines, p);
    std::vector<int> sig;
    for (int k = 0; k < tr.num_steps; ++k) {
      sig.push_back((tr.impulse[k](0) > 0) + 2 * (tr.impulse[k](2) > 0) + 4 * tr.spring_engaged[k]);
      for (int j = 0; j < 3; ++j) {  // torque-limit activity switches the penalty's kink
        const double omega = 0.5 * (tr.v[k](3 + j) + tr.v[k + 1](3 + j));
        const TorqueBounds<double> b = TorqueRange(cost_params.motors, j, omega);
        sig.push_back((tr.tau[k](j) > b.upper) + 2 * (tr.tau[k](j) < b.lower) + 4 * (omega > 0) +
                      8 * (omega < 0));
      }
    }
    return sig;
  };
  const auto sig0 = signature(x);
  for (int i = 0; i < n; ++i) {
    std::vector<double> xp = x, xm = x, rp(m), rm(m);
    xp[i] += step;
    xm[i] -= step;
    const double* pp[] = {xp.data()};
    const double* pm[] = {xm.data()};
    if (signature(xp) != sig0 || signature(xm) != sig0 || !f->Evaluate(pp, rp.data(), nullptr) ||
        !f->Evaluate(pm, rm.data(), nullptr)) {
      g.switch_parameters.push_back(i);
      continue;
    }
    double num = 0, den = 0;
    for (int k = 0; k < m; ++k) {
      const double fd = (rp[k] - rm[k]) / (2 * step);
      const double an = J[static_cast<size_t>(k) * n + i];
      num = std::max(num, std::abs(fd - an));
      den = std::max(den, std::abs(an));
    }
    g.relative_error[i] = num / std::max(den, 1e-8);
    if (g.relative_error[i] > g.max_relative_error) {
      g.max_relative_error = g.relative_error[i];
      g.worst_parameter = i;
    }
  }
  return g;
}

}  // namespace jumpsweep
