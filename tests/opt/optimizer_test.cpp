// The optimizer: improvement, exact gradients, feasibility, determinism, failures.
#include <doctest/doctest.h>

#include <thread>

#include "engine/pipeline/optimize.h"
#include "engine/search/initial_guess.h"
#include "engine/spec/motion_judge.h"
#include "engine/spec/run_motion.h"

using namespace jumpsweep;
using nlohmann::json;

namespace {
// A deliberately poor feasible motion: part of the way from the basin optimum to the linear stand-up
// (infeasible only by its 12 degree trunk tilt at t_f) and the optimum of its
// basin (a feasible 4 cm "no jump").
// A poor feasible biarticular start (0.120 m): 30 % of the linear guess
// blended with the winner of a 3000-evaluation global search at h. It was
// made that way by the search of the day; it is fixed here so that a change
// to the search does not change what these cases test (the case below
// needs an LM whose last point fails the final judge).
std::vector<double> PoorFeasibleStart() {
  return {2.3886912538685081,  1.8928039926068603,  0.37058801131610797, 0.4296550296233777,
          0.21599448903396018, -2.1711690351473085, -2.3195071034211394, -0.24088533219804845,
          -0.19649945780920128, -0.28845155745107809, 0.38620661235567971, 1.2685600171003533,
          -0.45449759740996032, -1.5217742397675718, -1.2638444719449025};
}
}  // namespace

TEST_CASE("the optimizer strictly improves a poor feasible start, and the result is feasible") {
  // 25 LM iterations: with 15, this start's two continuation stages accept
  // only 2 steps, and the result is the start itself (LM iterate 0, the
  // newest the final judge accepts).
  RunSpec spec = ResolveRunSpec({{"robot", "biarticular"}, {"starts", 1}, {"search.evaluations", 0}, {"solver.max_iterations", 25}});
  const auto x0 = PoorFeasibleStart();
  REQUIRE(x0.size() == 15);
  spec.free_points = x0;
  const auto before = Summarize(spec, spec.Model(), SimulateMotion(spec, x0));
  const MotionVerdict judged = MotionJudge(spec, FinalLadder()).Judge(x0);
  for (const auto& v : judged.violations) MESSAGE(v);
  REQUIRE(judged.feasible);
  const RunResult r = Optimize(spec);
  INFO(r.error);
  INFO(r.starts[0].message);
  REQUIRE(r.status == RunStatus::kOk);
  CHECK(r.starts[0].final_cost < r.starts[0].initial_cost);
  CHECK(r.starts[0].final_cost < 0.99 * r.starts[0].initial_cost);
  CHECK(r.summary.jump_height_m > before.jump_height_m);
  // Feasible by an independent re-simulation of the winning points.
  const auto again = Summarize(spec, spec.Model(), SimulateMotion(spec, r.free_points));
  CHECK(again.feasibility.feasible);
  CHECK(again.jump_height_m == r.summary.jump_height_m);
}

TEST_CASE("an LM whose last point fails the final judge keeps the newest iterate it accepts") {
  // The start of the case above with 15 iterations: the LM's last point
  // breaks the trunk angle at h by 0.06 deg (measured), the start does not.
  RunSpec spec = ResolveRunSpec({{"robot", "biarticular"}, {"starts", 1}, {"search.evaluations", 0}, {"solver.max_iterations", 15}});
  spec.free_points = PoorFeasibleStart();
  const RunResult r = Optimize(spec);
  INFO(r.error);
  const StartResult& row = r.starts.at(0);
  INFO(row.message);
  REQUIRE(row.message.find("the row is LM iterate") != std::string::npos);
  CHECK(row.status == RunStatus::kOk);
  CHECK(r.status == RunStatus::kOk);
  const MotionVerdict v = MotionJudge(spec, FinalLadder()).Judge(row.free_points);
  CHECK(v.feasible);
  CHECK(v.performance == row.performance);
}

TEST_CASE("exact Jacobian matches central differences at smooth points") {
  for (const char* robot : {"conventional", "biarticular"}) {
    const RunSpec spec = ResolveRunSpec({{"robot", robot}});
    const auto x = MakeStart(4, 99, 0.1, spec.sim.layout, spec.sim.q_start, spec.sim.q_final);
    // Per parameter: max over the residuals of |central difference - Jacobian|
    // over the column's largest Jacobian entry. Round-off-bound at step 1e-6
    // (the residuals come from 100 simulated steps): 6.5e-6 worst, 2.3e-7 at
    // 1e-5, 1.4e-5 at 1e-7. 1e-4 leaves 15x margin; a wrong derivative term
    // (a residual's, or one through the contact LCP) is off by O(1).
    const GradientCheck g = CheckGradient(spec, x, 1e-6);
    MESSAGE(std::string(robot) << ": max relative error " << g.max_relative_error << " (parameter "
                  << g.worst_parameter << "), " << g.switch_parameters.size() << " at switches");
    CHECK(g.switch_parameters.size() <= 5);
    CHECK(g.max_relative_error < 1e-4);
  }
}

TEST_CASE("feasibility detects planted torque, velocity and posture violations") {
  const json base = {{"robot", "conventional"}};
  const RunSpec ok = ResolveRunSpec(base);
  const auto x = PoorFeasibleStart();
  REQUIRE(Summarize(ok, ok.Model(), SimulateMotion(ok, x)).feasibility.feasible);
  auto violations = [&](json keys) {
    for (auto& [k, v] : base.items()) keys[k] = v;
    const RunSpec s = ResolveRunSpec(keys);
    return Summarize(s, s.Model(), SimulateMotion(s, x)).feasibility;
  };
  const auto torque = violations({{"limits.torque", 2.0}});
  CHECK_FALSE(torque.feasible);
  CHECK(torque.violations.front().find("torque") != std::string::npos);
  const auto vel = violations({{"limits.velocity", 1.0}});
  CHECK_FALSE(vel.feasible);
  CHECK(vel.violations.front().find("velocity") != std::string::npos);
  // Ending with the hip flexed 60 degrees tilts the trunk forward.
  const auto post = violations({{"q_final", {1.22, -0.262, -1.047}}});
  CHECK_FALSE(post.feasible);
  bool trunk = false;
  for (const auto& v : post.violations) trunk |= v.find("trunk angle") != std::string::npos;
  CHECK(trunk);
}

TEST_CASE("same spec, same result: repeated and concurrently with other runs") {
  const RunSpec spec = ResolveRunSpec({{"robot", "biarticular"}, {"starts", 4}, {"search.evaluations", 0}, {"solver.max_iterations", 5}});
  const RunSpec other = ResolveRunSpec({{"robot", "conventional"}, {"starts", 4}, {"search.evaluations", 0}, {"solver.max_iterations", 5}});
  const RunResult a = Optimize(spec);
  RunResult b, c;
  std::thread t1([&] { b = Optimize(spec, [](int n, const std::function<void(int)>& fn) {
                         std::vector<std::thread> ts;
                         for (int i = n - 1; i >= 0; --i) ts.emplace_back(fn, i);
                         for (auto& t : ts) t.join();
                       }); });
  std::thread t2([&] { c = Optimize(other); });
  t1.join();
  t2.join();
  REQUIRE(a.starts.size() == 4);
  CHECK(a.status == b.status);
  CHECK(a.best_start == b.best_start);
  CHECK(a.free_points == b.free_points);  // bit for bit
  for (size_t i = 0; i < a.starts.size(); ++i) {
    CHECK(a.starts[i].free_points == b.starts[i].free_points);
    CHECK(a.starts[i].final_cost == b.starts[i].final_cost);
  }
  // Perturbed starts depend on the run's content, not on `starts`.
  const RunSpec more = ResolveRunSpec({{"robot", "biarticular"}, {"starts", 5}, {"search.evaluations", 0}, {"solver.max_iterations", 5}});
  CHECK(Optimize(more).starts[3].free_points == a.starts[3].free_points);
}

TEST_CASE("a numerical failure is a failed start with a reason, not a crash") {
  // Link masses of 1e-300 kg: the contact LCP is numerically degenerate
  // (Lemke ends on a ray, enumeration finds no basis) at the first step.
  const RunSpec spec = ResolveRunSpec(
      {{"robot", "biarticular"},
       {"masses", {{"trunk", 1e-300}, {"thigh", 1e-300}, {"calf", 1e-300}, {"foot", 1e-300}}},
       {"starts", 2}, {"search.evaluations", 0}, {"solver.max_iterations", 3}});
  const RunResult r = Optimize(spec);
  REQUIRE(r.starts.size() == 2);
  bool any_failed = false;
  for (const auto& s : r.starts) {
    if (s.status == RunStatus::kFailed) {
      any_failed = true;
      CHECK_FALSE(s.error.empty());
    }
  }
  CHECK(any_failed);
  CHECK(r.status == RunStatus::kFailed);
  CHECK(r.error.find("LCP") != std::string::npos);
}

TEST_CASE("solver.max_iterations = 0 evaluates the starts without failing") {
  const RunSpec spec = ResolveRunSpec({{"starts", 2}, {"search.evaluations", 0}, {"solver.max_iterations", 0}});
  const RunResult r = Optimize(spec);
  for (const auto& s : r.starts) {
    CHECK(s.status != RunStatus::kFailed);
    CHECK(s.iterations == 0);
  }
}

TEST_CASE("search.rounds: each round's rows, a later round's saying which") {
  const json keys = {{"robot", "biarticular"}, {"starts", 1}, {"solver.max_iterations", 0}, {"search.polish", 0},
                     {"search.rescue", 0}, {"search.evaluations", 48}, {"search.popsize", 12},
                     {"search.scout", 1}, {"search.scouts", 2}, {"search.scout_rung", 12}, {"search.rounds", 3}};
  const RunResult r = Optimize(ResolveRunSpec(keys));
  std::vector<int> rows(3, 0);
  for (const StartResult& s : r.starts) {
    if (s.origin != StartOrigin::kGlobal) continue;
    CAPTURE(s.guess);
    const bool one = s.guess.find("(round 1, lambda 12") != std::string::npos;
    const bool two = s.guess.find("(round 2, lambda 12") != std::string::npos;
    CHECK(s.guess.find("round 0") == std::string::npos);
    ++rows[one ? 1 : two ? 2 : 0];
  }
  // Two scouts and restart 0 (its 48 evaluations) a round.
  CHECK(rows == std::vector<int>{3, 3, 3});
}
