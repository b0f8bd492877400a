// The robust objective (docs/codesign-and-robust.md): a run judged by its
// worst case over the nominal model and named scenarios.
//   - the key: scenario names are checked, "all" expands per robot, sorted;
//   - the judge agrees with an independent worst case (each scenario's model
//     judged on its own, on the final ladder), for the final judge
//     (ReplayCandidate) and the search's ranking (ScoreMotion);
//   - after cross-seeding, a robust run's value is at least the worst case
//     of the nominal optimum of the same cell (the issue's "never worse in
//     its worst case than the nominal optimum"), on a real SQLite file.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "engine/crossseed/cross_seed.h"
#include "engine/pipeline/optimize.h"
#include "engine/sched/scheduler.h"
#include "engine/search/initial_guess.h"
#include "engine/pipeline/search_score.h"
#include "engine/spec/robust.h"
#include "tests/crossseed/sweep_fixture.h"
#include "tests/temp_dir.h"

using namespace jumpsweep;
using jumpsweep::testing::MakeRun;
using jumpsweep::testing::RegisterAndRun;
using jumpsweep::testing::TempDir;
using jumpsweep::testing::TestCrossSeedOptions;

namespace {

// The worst case of `free` over the nominal model of `plain` and the named
// scenarios, each model judged on its own by the final judge (the run's
// MotionJudge combines them through RobustSpecs): (value, feasible in each).
std::pair<double, bool> IndependentWorstCase(const RunSpec& plain, const std::vector<double>& free,
                                             const std::vector<std::string>& names) {
  // Each model judged on its own, on the final judge's ladder h .. h/64 (a
  // stored row's, MODEL.md §7).
  const MotionVerdict nominal = MotionJudge(plain, FinalLadder()).Judge(free);
  double worst = nominal.performance;
  bool feasible = nominal.simulated && nominal.feasible;
  int found = 0;
  for (const auto& [name, s] : RobustnessScenarios(plain)) {
    if (std::find(names.begin(), names.end(), name) == names.end()) continue;
    ++found;
    const MotionVerdict r = MotionJudge(s, FinalLadder()).Judge(free);
    worst = std::min(worst, r.performance);
    feasible = feasible && r.simulated && r.feasible;
  }
  REQUIRE(found == static_cast<int>(names.size()));
  return {worst, feasible};
}

}  // namespace

TEST_CASE("robust key: names checked, 'all' per robot, sorted and deduplicated") {
  CHECK_THROWS_WITH_AS(ResolveRunSpec({{"robust", {"friction=0.3"}}}),
                       doctest::Contains("not a scenario"), SpecError);
  CHECK_THROWS_AS(ResolveRunSpec({{"robust", "friction=0.4"}}), SpecError);  // not a list
  CHECK_THROWS_WITH_AS(ResolveRunSpec({{"robot", "conventional"}, {"robust", {"stiffness+10%"}}}),
                       doctest::Contains("no spring"), SpecError);
  CHECK_THROWS_WITH_AS(
      ResolveRunSpec({{"robust", {"friction=0.4"}}, {"design", {{"spring.stiffness", {0, 1000}}}}}),
      doctest::Contains("not supported"), SpecError);
  const RunSpec conv = ResolveRunSpec({{"robot", "conventional"}, {"robust", {"all"}}});
  CHECK(conv.robust.size() == 10);  // 2 frictions, 4 links x 2
  const RunSpec bi = ResolveRunSpec({{"robust", {"all"}}});
  CHECK(bi.robust.size() == RobustScenarioNames().size());
  CHECK(RobustScenarioNames().size() == 14);
  CHECK(std::is_sorted(bi.robust.begin(), bi.robust.end()));
  // Order and repeats do not change the run key; an empty list is a plain run.
  const RunSpec a = ResolveRunSpec({{"robust", {"mass.trunk+5%", "friction=0.4"}}});
  const RunSpec b = ResolveRunSpec({{"robust", {"friction=0.4", "mass.trunk+5%", "friction=0.4"}}});
  CHECK(RunKey(a) == RunKey(b));
  const RunSpec plain = ResolveRunSpec(nlohmann::json::object());
  CHECK(RunKey(ResolveRunSpec({{"robust", nlohmann::json::array()}})) == RunKey(plain));
  CHECK(RunKey(a) != RunKey(plain));
  CHECK(RobustSpecs(a).size() == 2);
  CHECK(RobustSpecs(a)[0].second.robust.empty());
}

TEST_CASE("robust judge = validate's worst case, for the final judge and the search's ranking") {
  const std::vector<std::string> names = {"friction=0.4", "mass.calf-5%", "mass.trunk+5%",
                                          "stiffness+10%"};
  nlohmann::json keys = {{"robot", "biarticular"}, {"spring.stiffness", 20000},
                         {"spring.activation_angle_deg", -100}};
  const RunSpec plain = ResolveRunSpec(keys);
  keys["robust"] = names;
  const RunSpec robust = ResolveRunSpec(keys);
  int feasible_seen = 0, worse_seen = 0;
  for (int guess = 0; guess < 6; ++guess) {  // the three guesses and three perturbations
    const std::vector<double> x = MakeStart(guess, 7, kStartPerturbationRad, plain.sim.layout,
                                            plain.sim.q_start, plain.sim.q_final);
    const auto [worst, feasible] = IndependentWorstCase(plain, x, names);
    const StartResult judged = ReplayCandidate(robust, x, 0, {});
    CHECK(judged.performance == doctest::Approx(worst).epsilon(1e-12));
    CHECK(judged.feasible == feasible);
    const StartResult nominal = ReplayCandidate(plain, x, 0, {});
    CHECK(judged.nominal_performance == doctest::Approx(nominal.performance).epsilon(1e-12));
    // The search's ranking judges the same worst case; on the final ladder
    // (without the search's margins) it gives the same verdict too.
    const search::MotionScore score =
        ScoreMotion(ScoreContext(robust, FinalLadder()), x);
    CHECK(score.performance == doctest::Approx(worst).epsilon(1e-12));
    CHECK(score.feasible == feasible);
    feasible_seen += feasible;
    worse_seen += worst < nominal.performance - 1e-6;
  }
  // The check is not vacuous: some scenario lowers some motion's value.
  CHECK(worse_seen > 0);
  MESSAGE("robust judge: " << feasible_seen << " of 6 starts feasible in every scenario, "
                           << worse_seen << " lowered by a scenario");
}

TEST_CASE("cross-seeded, a robust run is never worse in its worst case than the nominal optimum") {
  TempDir dir;
  // friction=0.4 left the nominal optimum infeasible at h/16 .. h/64 (model
  // version 4), which makes the comparison below vacuous.
  const std::vector<std::string> names = {"friction=0.8", "mass.foot-5%"};
  const nlohmann::json base = {{"robot", "conventional"}, {"search.evaluations", 1200},
                               {"search.scout", 0}, {"search.polish", 1}, {"starts", 1}, {"solver.max_iterations", 20}};
  std::vector<nlohmann::json> cases = {base, base};
  cases[1]["robust"] = names;
  std::vector<SweepRun> runs;
  for (const auto& keys : cases) runs.push_back(MakeRun(keys));
  CHECK(crossseed::GroupKey(runs[0].canonical) == crossseed::GroupKey(runs[1].canonical));
  store::Store db = store::Store::Open(dir.File("r.db"));
  RegisterAndRun(db, "robust", runs);
  const crossseed::CrossSeedReport rep =
      crossseed::CrossSeed(db, "robust", runs, TestCrossSeedOptions(), nullptr);
  REQUIRE(rep.converged);
  const std::vector<store::Winner> w = store::CrossSeedLog(db).FrozenWinners("robust", rep.passes);
  REQUIRE(w[0].performance);
  REQUIRE(w[1].performance);
  // The nominal optimum's own worst case over the robust run's scenarios.
  const auto [nominal_worst, nominal_robust] = IndependentWorstCase(runs[0].spec, w[0].free_points, names);
  MESSAGE("nominal optimum " << *w[0].performance << " m, its worst case " << nominal_worst << " m ("
                             << std::string(nominal_robust ? "feasible" : "infeasible")
                             << " in every scenario); robust run " << *w[1].performance << " m");
  // The comparison means something only if the nominal optimum has a
  // feasible worst case here (it does for these two scenarios).
  REQUIRE(nominal_robust);
  CHECK(*w[1].performance >= nominal_worst - 1e-4);
  // The stored value is the robust run's own motion's worst case, and its
  // nominal value is not below it.
  const auto [own_worst, own_feasible] = IndependentWorstCase(runs[0].spec, w[1].free_points, names);
  CHECK(own_feasible);
  CHECK(*w[1].performance == doctest::Approx(own_worst).epsilon(1e-12));
  const auto row = store::Select(db.db(), "SELECT nominal_performance_m, worst_scenario, performance_m FROM results WHERE run_key = ?",
      {runs[1].key});
  const double nominal = std::get<double>(row.rows.at(0).at(0));
  CHECK(nominal >= *w[1].performance - 1e-12);
  const std::string worst = std::get<std::string>(row.rows[0][1]);
  CHECK((worst == "nominal" || std::find(names.begin(), names.end(), worst) != names.end()));
  // A plain run stores neither.
  const auto plain = store::Select(db.db(), "SELECT nominal_performance_m IS NULL AND worst_scenario IS NULL FROM results WHERE run_key = ?",
      {runs[0].key});
  CHECK(std::get<int64_t>(plain.rows.at(0).at(0)) == 1);
  // The nominal run is not beaten by the robust winner replayed nominally
  // (cross-seeding goes both ways).
  const auto [robust_nominal, robust_nominal_feasible] =
      IndependentWorstCase(runs[0].spec, w[1].free_points, {});
  CHECK(robust_nominal_feasible);  // feasible in every scenario, so in the nominal model too
  CHECK(*w[0].performance >= robust_nominal - 1e-4);
}
