// Stored motions as starts (MODEL.md §8): which winners of a database a run
// is offered, and what a run does with them, on a real SQLite file.
#include <doctest/doctest.h>

#include <algorithm>

#include "engine/crossseed/cross_seed.h"
#include "engine/crossseed/stored_starts.h"
#include "engine/pipeline/optimize.h"
#include "engine/sim/step_ladder.h"
#include "engine/spec/motion_judge.h"
#include "engine/store/results.h"
#include "tests/crossseed/sweep_fixture.h"
#include "tests/temp_dir.h"

using namespace jumpsweep;
using jumpsweep::testing::MakeRun;
using jumpsweep::testing::RegisterAndRun;
using jumpsweep::testing::TempDir;

namespace {

// One round (search.rounds): a cheap run, whose search is not under test.
// No ridge walk (search.walk 0): its end sits on the limits themselves,
// where the biarticular spring's torque can break a conventional winner,
// and the test below needs a donor that holds on both robots.
const nlohmann::json kCheap = {{"search.evaluations", 600}, {"search.rounds", 1}, {"search.polish", 1},
                               {"starts", 1}, {"solver.max_iterations", 20}, {"search.walk", 0}};

nlohmann::json Cheap(nlohmann::json keys) {
  for (auto& [k, v] : kCheap.items()) keys[k] = v;
  return keys;
}

store::StoredWinner Stored(const SweepRun& r, double performance, double point) {
  return {r.key, r.canonical.dump(), performance, std::vector<double>(15, point)};
}

}  // namespace

TEST_CASE("a run is offered its group's stored winners, best first, each motion once, never its own") {
  const SweepRun self = MakeRun({{"robot", "biarticular"}});
  const SweepRun conv = MakeRun({{"robot", "conventional"}});
  const SweepRun mono = MakeRun({{"robot", "monoarticular"}, {"seed", 3}});
  const SweepRun bi2 = MakeRun({{"robot", "biarticular"}, {"spring.stiffness", 5000}});
  const SweepRun broad = MakeRun({{"robot", "conventional"}, {"task", "broad"}});   // another group
  const SweepRun heavy = MakeRun({{"robot", "conventional"}, {"masses", "III"}});  // another group
  std::vector<store::StoredWinner> w = {Stored(self, 0.9, 0.0),  Stored(conv, 0.20, 0.1),
                                        Stored(mono, 0.30, 0.2), Stored(bi2, 0.30, 0.2),
                                        Stored(broad, 0.8, 0.3), Stored(heavy, 0.7, 0.4)};
  w.push_back({"not-json", "{", 0.5, std::vector<double>(15, 0.5)});
  const crossseed::StoredMotions motions(w);
  const auto got = motions.For(self.canonical, self.key);
  // mono and bi2 tie at 0.30 with the same motion: the smaller key, once.
  REQUIRE(got.size() == 2);
  CHECK(got[0].run_key == std::min(mono.key, bi2.key));
  CHECK(got[0].free_points == std::vector<double>(15, 0.2));
  CHECK(got[1].run_key == conv.key);
  // `exclude` (a sweep's own runs) removes donors.
  const auto without = motions.For(self.canonical, self.key, {mono.key, bi2.key});
  REQUIRE(without.size() == 1);
  CHECK(without[0].run_key == conv.key);
  // At most kMaxStoredStarts, the best ones.
  std::vector<store::StoredWinner> many;
  for (int i = 0; i < 3 * crossseed::kMaxStoredStarts; ++i) {
    const SweepRun r = MakeRun({{"robot", "conventional"}, {"seed", i}});
    many.push_back(Stored(r, 0.01 * i, 0.001 * i));
  }
  const auto capped = crossseed::StoredMotions(many).For(self.canonical, self.key);
  REQUIRE(capped.size() == crossseed::kMaxStoredStarts);
  CHECK(capped.front().free_points == many.back().free_points);
}

TEST_CASE("a run starts from the stored winners of its group and keeps the best it can judge feasible") {
  TempDir dir;
  store::Store db = store::Store::Open(dir.File("runs.db"));
  // A first sweep: one cheap conventional run, stored.
  const SweepRun first = MakeRun(Cheap({{"robot", "conventional"}, {"seed", 1}}));
  RegisterAndRun(db, "first", {first});
  const std::vector<store::StoredWinner> winners = store::Results(db).OkWinners();
  REQUIRE(winners.size() == 1);
  CHECK(winners[0].key == first.key);
  // A biarticular run of the same group (another seed: another search).
  const SweepRun next = MakeRun(Cheap({{"robot", "biarticular"}, {"seed", 2}}));
  const auto stored = crossseed::StoredMotions(winners).For(next.canonical, next.key);
  REQUIRE(stored.size() == 1);
  const RunResult alone = Optimize(next.spec);
  const RunResult reused = Optimize(next.spec, {}, stored);
  int rows = 0;
  const StartResult* replay = nullptr;
  for (const StartResult& s : reused.starts) {
    if (s.origin != StartOrigin::kStored) continue;
    ++rows;
    CHECK(s.donor_key == first.key);
    if (s.guess == "replay of " + first.key.substr(0, 12)) replay = &s;
  }
  REQUIRE(replay != nullptr);
  // The replay is judged by the run's own final judge: the motion is the
  // donor's, the torques are the biarticular robot's.
  const MotionVerdict v = MotionJudge(next.spec, FinalLadder()).Judge(winners[0].free_points);
  CHECK(replay->feasible == v.feasible);
  REQUIRE(v.feasible);  // measured: the conventional winner holds on the biarticular robot
  CHECK(replay->performance == v.performance);
  CHECK(rows == 2);  // the replay and its polish
  REQUIRE(reused.status == RunStatus::kOk);
  CHECK(reused.summary.performance >= v.performance);
  // Without stored starts the rows are the run's own search; with them the
  // own search comes first, row for row the same (merge relies on it).
  for (const StartResult& s : alone.starts) CHECK(s.origin != StartOrigin::kStored);
  REQUIRE(reused.starts.size() == alone.starts.size() + static_cast<size_t>(rows));
  for (size_t i = 0; i < alone.starts.size(); ++i) {
    CHECK(reused.starts[i].guess == alone.starts[i].guess);
    CHECK(reused.starts[i].performance == alone.starts[i].performance);
    CHECK(reused.starts[i].free_points == alone.starts[i].free_points);
  }
  if (alone.status == RunStatus::kOk) {
    REQUIRE(reused.status == RunStatus::kOk);
    CHECK(reused.summary.performance >= alone.summary.performance);
  }
}
