#include "engine/pipeline/local_solve.h"

#include <algorithm>
#include <chrono>

#include "engine/opt/lm_solve.h"
#include "engine/pipeline/judge.h"
#include "engine/pipeline/row_judge.h"
#include "engine/search/initial_guess.h"
#include "engine/sim/simulate_double.h"
#include "engine/spec/design.h"

namespace jumpsweep {
namespace {

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string GuessName(int index) {
  const std::string base = InitialGuessName(static_cast<InitialGuess>(index % 3));
  return index < 3 ? base : "perturbed:" + base;
}

// LM iterates judged, newest first, when the LM's last point fails the final
// judge: at most this many (each costs up to 127 simulations at h).
constexpr int kWalkBack = 8;

}  // namespace

uint64_t StartSeed(const RunSpec& spec) {
  nlohmann::json j = CanonicalJson(spec);
  j.erase("starts");
  const std::string text = j.dump();
  uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bit
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h ^ static_cast<uint64_t>(spec.seed);
}

JumpCostParams JumpCostParamsOf(const RunSpec& spec) {
  JumpCostParams p;
  p.task = spec.task;
  p.sim = spec.sim;
  p.weights = spec.weights;
  // The LM solves at h only: its limits carry the search margin, so that a
  // point riding them at h is still within the judge's at h/2 .. h/8
  // (MODEL.md §6, §8).
  const double f = 1.0 - spec.search.margin;
  p.motors = spec.limits.motors.Scaled(f);
  p.velocity_limit_radps = f * spec.limits.velocity_radps;
  p.velocity_on = spec.velocity_on;
  p.touchdown_speed_mps = f * spec.limits.touchdown_speed_mps;
  p.touchdown_zone_m = spec.limits.touchdown_zone_m / f;
  return p;
}

StartResult LocalSolve(const RunSpec& spec, std::vector<double> x, StartResult s, int stages) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const RobotModel model = spec.Model();
    const JointSplines splines = MakeJointSplines(spec.sim);
    LmSolution lm = SolveLm(JumpCostParamsOf(spec), model, splines, spec.solver, std::move(x), stages,
                            "start " + std::to_string(s.index));
    s.initial_cost = lm.initial_cost;
    s.final_cost = lm.final_cost;
    s.iterations = lm.iterations;
    s.termination = lm.termination;
    s.message = lm.message;
    s.evaluations = s.iterations + 1;
    ClampToJointBox(spec, &lm.x);
    s.free_points = lm.x;
    const Judge judge(spec, FinalLadder());
    JudgeRow(judge, {}, &s);
    // The LM sees the rules at h only (and some not at all), so its last
    // point can fail the final judge while an earlier point of its path
    // passes: the row is then the newest iterate the final judge accepts
    // (kWalkBack of them judged, spread over the path, the start last).
    const std::vector<std::vector<double>>& path = lm.path;
    if (s.status == RunStatus::kInfeasible && !lm.failed && path.size() > 1) {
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
    if (lm.failed) {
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
  s.origin = StartOrigin::kLocal;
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
  s.origin = StartOrigin::kPolish;
  s.guess = "polish of " + what;
  // The plain run of the design (the spec itself without design keys).
  const RunSpec designed = DesignedSpec(spec, design);
  StartResult p = LocalSolve(designed, x, std::move(s), 1);
  p.design = DesignValues(spec, designed);
  return p;
}

StartResult ReplayCandidate(const RunSpec& spec, const std::vector<double>& x, int index,
                            const std::vector<double>& design) {
  StartResult s;
  s.index = index;
  s.free_points = x;
  try {
    const RunSpec designed = DesignedSpec(spec, design);
    s.design = DesignValues(spec, designed);
    JudgeRow(Judge(designed, FinalLadder()), {}, &s);
  } catch (const std::exception& e) {
    s.status = RunStatus::kFailed;
    s.error = std::string("exception: ") + e.what();
  }
  return s;
}

GradientCheck CheckGradient(const RunSpec& spec, const std::vector<double>& x, double step) {
  return CheckGradient(JumpCostParamsOf(spec), spec.Model(), x, step);
}

}  // namespace jumpsweep
