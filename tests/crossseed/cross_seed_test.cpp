// Cross-seeding on a real SQLite file: after the passes no run is beaten by
// another run's winner replayed on it, improvements say where they came
// from, values only improve, and a rerun does nothing.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "engine/crossseed/cross_seed.h"
#include "engine/sched/scheduler.h"
#include "engine/pipeline/search_score.h"
#include "tests/crossseed/sweep_fixture.h"
#include "tests/temp_dir.h"

using namespace jumpsweep;
using jumpsweep::testing::MakeRun;
using jumpsweep::testing::RegisterAndRun;
using jumpsweep::testing::TempDir;
using jumpsweep::testing::TestCrossSeedOptions;

namespace {

// A small sweep of one group (vertical, paper masses) with cheap searches (one round each),
// plus a broad-jump run, which is in another group.
std::vector<SweepRun> SmallSweep() {
  const nlohmann::json base = {{"search.evaluations", 600}, {"search.rounds", 1}, {"search.polish", 1},
                               {"starts", 1}, {"solver.max_iterations", 20}};
  std::vector<nlohmann::json> cases = {
      {{"robot", "conventional"}},
      {{"robot", "biarticular"}, {"spring.stiffness", 5000}, {"spring.activation_angle_deg", -100}},
      {{"robot", "biarticular"}, {"spring.stiffness", 15000}, {"spring.activation_angle_deg", -80}},
      {{"robot", "monoarticular"}, {"spring.stiffness", 10000}},
      {{"robot", "conventional"}, {"task", "broad"}}};
  std::vector<SweepRun> runs;
  for (auto keys : cases) {
    for (auto& [k, v] : base.items()) keys[k] = v;
    runs.push_back(MakeRun(keys));
  }
  return runs;
}

double ValueOf(const store::Winner& w) { return w.performance ? *w.performance : -INFINITY; }

// The largest amount by which a winner replayed on another run of its group,
// feasible there, beats that run's value (m); 0 if none.
double WorstReplayGap(const std::vector<SweepRun>& runs, const std::vector<store::Winner>& winners,
                      int* beaten) {
  double worst = 0;
  *beaten = 0;
  for (size_t c = 0; c < runs.size(); ++c) {
    const ScoreContext ctx(runs[c].spec);
    bool is_beaten = false;
    for (size_t d = 0; d < runs.size(); ++d) {
      if (d == c || winners[d].free_points.empty()) continue;
      if (crossseed::GroupKey(runs[c].canonical) != crossseed::GroupKey(runs[d].canonical)) continue;
      const search::MotionScore s = ScoreMotion(ctx, winners[d].free_points);
      if (!s.feasible) continue;
      const double gap = s.performance - ValueOf(winners[c]);
      worst = std::max(worst, gap);
      is_beaten |= gap > 1e-3;
    }
    *beaten += is_beaten;
  }
  return worst;
}

}  // namespace

TEST_CASE("groups: the spring and the search do not split a group; task and masses do") {
  const auto runs = SmallSweep();
  CHECK(crossseed::GroupKey(runs[0].canonical) == crossseed::GroupKey(runs[1].canonical));
  CHECK(crossseed::GroupKey(runs[0].canonical) == crossseed::GroupKey(runs[3].canonical));
  CHECK(crossseed::GroupKey(runs[0].canonical) != crossseed::GroupKey(runs[4].canonical));
  auto masses = runs[0].canonical;
  masses["masses"] = "II";
  CHECK(crossseed::GroupKey(runs[0].canonical) != crossseed::GroupKey(masses));
}

TEST_CASE("after cross-seeding no run is beaten by another run's winner by more than 1 mm") {
  TempDir dir;
  const auto runs = SmallSweep();
  store::Store db = store::Store::Open(dir.File("x.db"));
  RegisterAndRun(db, "small", runs);

  const auto before = store::CrossSeedLog(db).FrozenWinners("small", 0);
  int beaten_before = 0;
  const double gap_before = WorstReplayGap(runs, before, &beaten_before);
  MESSAGE("before cross-seeding: " << beaten_before << " of " << runs.size()
                                   << " runs beaten by a replay, worst by " << gap_before << " m");

  const crossseed::CrossSeedOptions opt = TestCrossSeedOptions();
  const crossseed::CrossSeedReport rep = crossseed::CrossSeed(db, "small", runs, opt, nullptr);
  CHECK(rep.skipped.empty());
  CHECK(rep.converged);
  CHECK(rep.passes >= 1);

  // The stored results, re-read: the winners now.
  std::vector<store::Winner> after = store::CrossSeedLog(db).FrozenWinners("small", rep.passes);
  int beaten_after = 0;
  const double gap_after = WorstReplayGap(runs, after, &beaten_after);
  MESSAGE("after " << rep.passes << " pass(es): " << beaten_after << " beaten, worst gap " << gap_after << " m");
  CHECK(gap_after <= 1e-3);

  for (size_t i = 0; i < runs.size(); ++i) {
    CHECK(ValueOf(after[i]) >= ValueOf(before[i]));  // only ever improves
    // The results table holds the final winner.
    const auto t = store::Select(db.db(), "SELECT performance_m, free_points_json, best_origin FROM results WHERE run_key = ?",
                             {runs[i].key});
    if (after[i].performance) {
      CHECK(std::get<double>(t.rows.at(0).at(0)) == *after[i].performance);
    }
  }
  // Every improvement names its donor and pass, and its rows are in `starts`.
  const auto imp = store::Select(db.db(), "SELECT c.run_key, c.donor_key, c.pass, r.best_origin FROM cross_seed AS c "
      "JOIN results AS r ON r.run_key = c.run_key WHERE c.improved = 1");
  MESSAGE(imp.rows.size() << " improvement(s)");
  for (const auto& row : imp.rows) {
    CHECK(std::holds_alternative<std::string>(row[1]));
    CHECK(row[3] == store::Value(std::string("cross-seed")));
    CHECK(std::get<int64_t>(row[2]) >= 1);
    const auto rows = store::Select(db.db(), "SELECT count(*) FROM starts WHERE run_key = ? AND origin = 'cross-seed' AND donor_key = ? AND pass = ?",
        {row[0], row[1], row[2]});
    CHECK(std::get<int64_t>(rows.rows[0][0]) >= 1);
  }
  // A rerun finds the sweep converged and changes nothing.
  const auto snapshot = store::Select(db.db(), "SELECT run_key, performance_m, free_points_json FROM results ORDER BY run_key");
  const crossseed::CrossSeedReport again = crossseed::CrossSeed(db, "small", runs, opt, nullptr);
  CHECK(again.converged);
  CHECK(again.improved == 0);
  CHECK(store::Select(db.db(), "SELECT run_key, performance_m, free_points_json FROM results ORDER BY run_key").rows ==
        snapshot.rows);
}


// A sweep file that grows (more seeds, more cells) after its cross-seeding
// converged: the next run cross-seeds again, every old and new winner
// replayed on every run of its group, so that no run, old or new, is beaten
// by a replay (before the fix the earlier convergence was taken as final and
// the new runs were never cross-seeded).
TEST_CASE("runs added to a cross-seeded sweep are cross-seeded with it") {
  TempDir dir;
  auto runs = SmallSweep();
  const SweepRun added = runs.back();  // held back: it joins later
  runs.pop_back();
  const SweepRun extra = runs.at(1);
  runs.erase(runs.begin() + 1);
  store::Store db = store::Store::Open(dir.File("x.db"));
  RegisterAndRun(db, "grows", runs);
  const crossseed::CrossSeedOptions opt = TestCrossSeedOptions();
  const crossseed::CrossSeedReport first = crossseed::CrossSeed(db, "grows", runs, opt, nullptr);
  REQUIRE(first.converged);
  // The sweep grows by two runs (one in the group, one in another group).
  runs.push_back(extra);
  runs.push_back(added);
  RegisterAndRun(db, "grows", runs);
  const crossseed::CrossSeedReport again = crossseed::CrossSeed(db, "grows", runs, opt, nullptr);
  CHECK(again.skipped.empty());
  CHECK(again.converged);
  CHECK(again.passes > first.passes);
  for (const SweepRun& r : runs) {  // every run, old and new, has a row of the last pass
    CHECK(store::Select(db.db(), "SELECT count(*) FROM cross_seed WHERE sweep_name = 'grows' AND run_key = ? AND pass = ?",
                    {r.key, static_cast<int64_t>(again.passes)})
              .rows[0][0] == store::Value(int64_t{1}));
  }
  int beaten = 0;
  const double gap =
      WorstReplayGap(runs, store::CrossSeedLog(db).FrozenWinners("grows", again.passes), &beaten);
  CHECK(gap <= 1e-3);
  CHECK(beaten == 0);
  // And a third call is converged at once.
  CHECK(crossseed::CrossSeed(db, "grows", runs, opt, nullptr).passes == again.passes);
}

// Co-design (engine/spec/design.h): a run whose design bounds hold another
// run's fixed design can replay that run's winner at that design, so after
// cross-seeding the co-design value is at least every such cell's value.
TEST_CASE("co-design: the design run is never beaten by a fixed-design cell inside its bounds") {
  TempDir dir;
  const nlohmann::json base = {{"search.evaluations", 600}, {"search.rounds", 1}, {"search.polish", 1},
                               {"starts", 1}, {"solver.max_iterations", 20}};
  // A 3 x 3 grid of fixed designs inside the bounds, a conventional cell
  // outside them, and the co-design run, all with the same search budget.
  std::vector<nlohmann::json> cases;
  for (double k : {5000, 10000, 15000}) {
    for (double theta : {-100, -90, -80}) {
      cases.push_back({{"robot", "biarticular"}, {"spring.stiffness", k},
                       {"spring.activation_angle_deg", theta}});
    }
  }
  cases.push_back({{"robot", "conventional"}});
  cases.push_back({{"robot", "biarticular"},
                   {"design", {{"spring.stiffness", {1000, 20000}}, {"spring.activation_angle_deg", {-120, -60}}}}});
  const int conventional = 9, codesign = 10;

  std::vector<SweepRun> runs;
  for (auto keys : cases) {
    for (auto& [k, v] : base.items()) {
      if (!keys.contains(k)) keys[k] = v;
    }
    runs.push_back(MakeRun(keys));
  }
  // One group: the design does not split it.
  CHECK(crossseed::GroupKey(runs[codesign].canonical) == crossseed::GroupKey(runs[0].canonical));
  store::Store db = store::Store::Open(dir.File("d.db"));
  RegisterAndRun(db, "codesign", runs);
  const crossseed::CrossSeedOptions opt = TestCrossSeedOptions();
  const crossseed::CrossSeedReport rep = crossseed::CrossSeed(db, "codesign", runs, opt, nullptr);
  REQUIRE(rep.converged);
  const std::vector<store::Winner> w =
      store::CrossSeedLog(db).FrozenWinners("codesign", rep.passes);
  REQUIRE(w[codesign].performance);
  double best_cell = -INFINITY;
  for (int fixed = 0; fixed < 9; ++fixed) {  // k = 0 (conventional) lies outside [1000, 20000]
    REQUIRE(w[fixed].performance);
    best_cell = std::max(best_cell, *w[fixed].performance);
  }
  CHECK(*w[codesign].performance >= best_cell - 1e-3);
  MESSAGE("co-design " << *w[codesign].performance << " m, best of the 3 x 3 grid " << best_cell
                       << " m, conventional " << w[conventional].performance.value_or(NAN) << " m");
  // The stored design values lie in the bounds, and the stored motion at
  // those values gives the stored value.
  const auto row = store::Select(db.db(), "SELECT design_json, performance_m FROM results WHERE run_key = ?",
                             {runs[codesign].key});
  const nlohmann::json design = nlohmann::json::parse(std::get<std::string>(row.rows.at(0).at(0)));
  const double k = design.at("spring.stiffness"), theta = design.at("spring.activation_angle_deg");
  CHECK(k >= 1000);
  CHECK(k <= 20000);
  CHECK(theta >= -120);
  CHECK(theta <= -60);
  nlohmann::json fixed = runs[codesign].canonical;
  fixed.erase("design");
  fixed["spring.stiffness"] = k, fixed["spring.activation_angle_deg"] = theta;
  fixed["spline.free_points"] = w[codesign].free_points;
  const RunSpec replay = ResolveRunSpec(fixed);
  // Judged as every stored row is (the final judge, h .. h/64, the limits
  // themselves): the search's judge adds margins, which a stored winner need
  // not keep (a rescue or a refinement may use them).
  const search::MotionScore s =
      ScoreMotion(ScoreContext(replay, FinalLadder()), w[codesign].free_points);
  CHECK(s.feasible);
  CHECK(s.performance == doctest::Approx(std::get<double>(row.rows[0][1])).epsilon(1e-12));
}

// A co-design run's winner is a motion at a design: another co-design run
// replays it at that design (the cross_seed rows carry it from pass to
// pass), not at the donor's nominal design. Two mass co-design runs that
// differ only in their seed end with the same masses and the same value, to
// cross-seeding's tolerance (a replay must beat a run by more than
// opt.tolerance_m, 0.1 mm, to replace its winner; each run's own polish of
// the shared motion may end a few micrometres apart).
TEST_CASE("co-design donors are replayed at their winning design") {
  TempDir dir;
  std::vector<SweepRun> runs;
  for (int seed : {0, 1}) {
    runs.push_back(MakeRun({{"robot", "conventional"}, {"seed", seed}, {"search.evaluations", 600},
                             {"search.rounds", 1}, {"search.polish", 1}, {"starts", 1}, {"solver.max_iterations", 20},
                             {"design", {{"masses", {0.2, 3.0}}}}}));
  }
  store::Store db = store::Store::Open(dir.File("m.db"));
  RegisterAndRun(db, "masses", runs);
  const std::vector<store::Winner> w0 = store::CrossSeedLog(db).FrozenWinners("masses", 0);
  REQUIRE(w0[0].performance);
  REQUIRE(w0[1].performance);
  REQUIRE(w0[0].design.size() == 4);
  // The seeds' own searches differ (else this test shows nothing).
  REQUIRE(std::abs(*w0[0].performance - *w0[1].performance) > 1e-3);
  const crossseed::CrossSeedOptions opt = TestCrossSeedOptions();
  const crossseed::CrossSeedReport rep = crossseed::CrossSeed(db, "masses", runs, opt, nullptr);
  REQUIRE(rep.converged);
  const std::vector<store::Winner> w = store::CrossSeedLog(db).FrozenWinners("masses", rep.passes);
  MESSAGE("seeds " << *w0[0].performance << ", " << *w0[1].performance << " m; cross-seeded "
                   << *w[0].performance << ", " << *w[1].performance << " m");
  CHECK(std::abs(*w[0].performance - *w[1].performance) <= opt.tolerance_m);
  REQUIRE(w[0].design.size() == 4);
  REQUIRE(w[1].design.size() == 4);
  for (int i = 0; i < 4; ++i) {
    CAPTURE(w[0].design[i].first);
    CHECK(w[0].design[i].second == doctest::Approx(w[1].design[i].second).epsilon(1e-9));
  }
}
