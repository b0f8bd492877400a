// The ridge walk (engine/opt/ridge_walk.h) and its LP: the LP's optimum of
// a known program; the rules' rows against central differences of their
// values; and a walk from a best-known motion keeps only points its judge
// accepts, never loses value, and is the same walk twice.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <map>

#include "engine/opt/linear_program.h"
#include "engine/opt/ridge_walk.h"
#include "engine/spec/motion_judge.h"

using namespace jumpsweep;

TEST_CASE("the LP: the optimum of a known program, and no point when there is none") {
  // max x + y  s.t.  x + 2y <= 4,  3x + y <= 6,  0 <= x, y <= 10: at (1.6, 1.2).
  LinearProgram lp;
  lp.c = Eigen::Vector2d(1, 1);
  lp.A.resize(2, 2);
  lp.A << 1, 2, 3, 1;
  lp.b = Eigen::Vector2d(4, 6);
  lp.lower = Eigen::Vector2d(0, 0);
  lp.upper = Eigen::Vector2d(10, 10);
  const LpSolution s = SolveLinearProgram(lp);
  REQUIRE(s.solved);
  CHECK(s.x(0) == doctest::Approx(1.6));
  CHECK(s.x(1) == doctest::Approx(1.2));
  CHECK(s.objective == doctest::Approx(2.8));
  lp.b = Eigen::Vector2d(-1, 6);  // x + 2y <= -1 with x, y >= 0
  const LpSolution none = SolveLinearProgram(lp);
  CHECK_FALSE(none.solved);
  CHECK(none.status == "no feasible point");
  // Runs solve their walks' LPs on several threads at once.
  CHECK(LinearProgramsAreReentrant());
}

namespace {

struct Cell {
  RunSpec spec;
  std::vector<double> x;
  double value;
};

Cell BestKnown(const std::string& name) {
  std::ifstream in(std::string(JUMPSWEEP_REPORTS_DIR) + "/best_known.json");
  REQUIRE(in.good());
  const nlohmann::json c = nlohmann::json::parse(in).at(name);
  return {ResolveRunSpec(c.at("keys")), c.at("free_points").get<std::vector<double>>(),
          c.at("value_m").get<double>()};
}

}  // namespace

TEST_CASE("each rule's row and J_perf's gradient agree with central differences") {
  const Cell c = BestKnown("VIII broad conventional");
  const MotionJudge judge(c.spec, {1, 8});
  const auto rows_at = [&](const std::vector<double>& x) {
    return LinearizeRules(judge.model(), judge.ladder(), judge.limits(), x, /*row_window=*/0.3);
  };
  const RuleRows at = rows_at(c.x);
  REQUIRE(at.simulated);
  CHECK(at.value == doctest::Approx(c.value).epsilon(1e-12));
  REQUIRE(at.g.size() > 100);
  std::map<int64_t, int> row_of;
  for (size_t i = 0; i < at.key.size(); ++i) row_of[at.key[i]] = static_cast<int>(i);
  // Per row: the largest |a_ij - fd_ij| over j, against the row's own scale.
  const double eps = 1e-7;
  std::vector<double> worst(at.g.size(), 0.0);
  std::vector<bool> seen(at.g.size(), true);
  double perf_error = 0;
  for (size_t j = 0; j < c.x.size(); ++j) {
    std::vector<double> up = c.x, down = c.x;
    up[j] += eps;
    down[j] -= eps;
    const RuleRows ru = rows_at(up), rd = rows_at(down);
    REQUIRE(ru.simulated);
    REQUIRE(rd.simulated);
    perf_error = std::max(perf_error, std::abs((ru.value - rd.value) / (2 * eps) - at.grad(j)));
    std::map<int64_t, double> gu, gd;
    for (size_t i = 0; i < ru.key.size(); ++i) gu[ru.key[i]] = ru.g[i];
    for (size_t i = 0; i < rd.key.size(); ++i) gd[rd.key[i]] = rd.g[i];
    for (size_t i = 0; i < at.key.size(); ++i) {
      if (!gu.count(at.key[i]) || !gd.count(at.key[i])) {
        seen[i] = false;
        continue;
      }
      const double fd = (gu[at.key[i]] - gd[at.key[i]]) / (2 * eps);
      worst[i] = std::max(worst[i], std::abs(fd - at.a[i](j)) / (1.0 + at.a[i].lpNorm<Eigen::Infinity>()));
    }
  }
  CHECK(perf_error < 1e-4 * (1.0 + at.grad.lpNorm<Eigen::Infinity>()));
  int checked = 0, agree = 0;
  for (size_t i = 0; i < worst.size(); ++i) {
    if (!seen[i]) continue;
    ++checked;
    agree += worst[i] < 1e-4;
    if (worst[i] >= 1e-4) MESSAGE(RuleRowName(at.key[i], judge.ladder()) << ": " << worst[i]);
  }
  INFO(agree << " of " << checked << " rows agree");
  CHECK(checked > 100);
  CHECK(agree == checked);
}

TEST_CASE("a walk from a best-known motion keeps only accepted points, never loses, and repeats") {
  const Cell c = BestKnown("III conventional");
  const MotionJudge rules(c.spec, FullLadder());
  const MotionJudge final_judge(c.spec, FinalLadder());
  int calls = 0;
  std::vector<double> accepted_values;
  const RidgeJudge judge = [&](const std::vector<double>& x) -> std::optional<double> {
    ++calls;
    const MotionVerdict v = final_judge.Judge(x.data(), false);
    return v.feasible ? std::optional<double>(v.performance) : std::nullopt;
  };
  std::vector<double> lower(c.x.size()), upper(c.x.size());
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < c.spec.sim.layout.num_free; ++i) {
      lower[j * c.spec.sim.layout.num_free + i] = kJointLower[j];
      upper[j * c.spec.sim.layout.num_free + i] = kJointUpper[j];
    }
  }
  RidgeWalkOptions options;
  options.max_iterations = 30;
  const RidgeWalkResult a = WalkRidge(rules.model(), rules.ladder(), rules.limits(), lower, upper, c.x,
                                      c.value, judge, options);
  CHECK(a.value >= c.value);
  CHECK(a.judged == calls);
  CHECK(a.iterations <= options.max_iterations);
  CHECK_FALSE(a.stop.empty());
  const MotionVerdict end = final_judge.Judge(a.x.data(), true);
  for (const auto& why : end.violations) MESSAGE(why);
  CHECK(end.feasible);
  CHECK(end.performance == a.value);
  CHECK_FALSE(a.binding.empty());  // a best-known motion rides some rule
  const RidgeWalkResult b = WalkRidge(rules.model(), rules.ladder(), rules.limits(), lower, upper, c.x,
                                      c.value, judge, options);
  CHECK(b.x == a.x);
  CHECK(b.value == a.value);
}
