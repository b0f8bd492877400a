// The rescue (engine/pipeline/rescue.h): a global best that fails the final
// judge by a hair is searched around, ranked by the final judge, and the
// best candidate becomes a row; deterministic, and only when it is needed.
#include <doctest/doctest.h>

#include <thread>

#include "engine/pipeline/rescue.h"
#include "engine/pipeline/row_judge.h"

using namespace jumpsweep;

namespace {

// A motion a default search (one restart, 40000 evaluations) ended on for
// the biarticular robot at k = 15000 N/m, theta0 = -100 deg: feasible at h
// and h/8 with the search's margins, rejected by the final judge (its trunk
// is 10.0001 deg from upright at t_f at h/2).
const std::vector<double> kNearMiss = {
    3.1415921161666915, 1.0789653328986524,  1.5328023711550236,     -2.699648817796546,
    2.1134239841270017, -2.5179974852250204, -2.41412108104943,      -7.4178656905455955e-06,
    -7.877252764725541e-07, -0.007039158299304962, -0.4659828073279011, 2.2878502747832887,
    -1.100900954143395,  -1.6422567409112303, 1.7091311660442334};

RunSpec NearMissSpec(int rescue) {
  return ResolveRunSpec({{"robot", "biarticular"}, {"spring.stiffness", 15000},
                         {"spring.activation_angle_deg", -100}, {"search.rescue", rescue}});
}

// One restart whose best is `x`, scored by the search, and its row judged
// by the final judge.
struct Searched {
  search::GlobalSearchResult global;
  std::vector<StartResult> rows;
};
Searched OneRestart(const RunSpec& spec, const ScoreContext& context, const std::vector<double>& x) {
  Searched s;
  search::RestartRecord r;
  r.best = {x, ScoreMotion(context, x)};
  s.global.best = r.best;
  s.global.restarts.push_back(r);
  StartResult row;
  row.free_points = Split(context, x).motion;
  JudgeRow(Judge(spec, FinalLadder()), {}, &row);
  s.rows.push_back(row);
  return s;
}

void Threads(int n, const std::function<void(int)>& fn) {
  std::vector<std::thread> ts;
  for (int i = n - 1; i >= 0; --i) ts.emplace_back(fn, i);
  for (auto& t : ts) t.join();
}

}  // namespace

TEST_CASE("the rescue finds a feasible neighbour of a global best the final judge rejects") {
  const RunSpec spec = NearMissSpec(120);
  const ScoreContext context(spec);
  const Searched s = OneRestart(spec, context, kNearMiss);
  REQUIRE(s.global.best.score.feasible);           // the search's judge accepts it
  REQUIRE(s.rows[0].status == RunStatus::kInfeasible);  // the final judge does not
  const auto sequential = [](int n, const std::function<void(int)>& fn) {
    for (int i = 0; i < n; ++i) fn(i);
  };
  const std::optional<StartResult> a = Rescue(spec, context, s.global, s.rows, sequential, 1);
  REQUIRE(a);
  CHECK(a->origin == StartOrigin::kRescue);
  CHECK(a->index == 1);
  CHECK(a->status == RunStatus::kOk);
  CHECK(a->evaluations <= 120);
  CHECK(a->evaluations % kRescuePopulation == 0);
  MESSAGE("rescued: " << a->performance << " m (the near miss " << s.rows[0].performance << " m) after "
                      << a->evaluations << " evaluations");
  CHECK(a->performance > 0.99 * s.rows[0].performance);
  // Its row is what the final judge says of its point.
  StartResult again;
  again.free_points = a->free_points;
  JudgeRow(Judge(spec, FinalLadder()), {}, &again);
  CHECK(again.status == RunStatus::kOk);
  CHECK(again.performance == a->performance);
  // The same on any thread schedule.
  const std::optional<StartResult> b = Rescue(spec, context, s.global, s.rows, Threads, 1);
  REQUIRE(b);
  CHECK(b->free_points == a->free_points);
  CHECK(b->evaluations == a->evaluations);
}

TEST_CASE("no rescue when it is off, or when the final judge accepts the global best") {
  const RunSpec off = NearMissSpec(0);
  const ScoreContext off_context(off);
  const Searched s = OneRestart(off, off_context, kNearMiss);
  CHECK_FALSE(Rescue(off, off_context, s.global, s.rows, {}, 1));
  // A motion the final judge accepts: the rescue's own.
  const RunSpec spec = NearMissSpec(120);
  const ScoreContext context(spec);
  const Searched near = OneRestart(spec, context, kNearMiss);
  const std::optional<StartResult> r = Rescue(spec, context, near.global, near.rows, {}, 1);
  REQUIRE(r);
  const Searched accepted = OneRestart(spec, context, r->free_points);
  REQUIRE(accepted.rows[0].status == RunStatus::kOk);
  CHECK_FALSE(Rescue(spec, context, accepted.global, accepted.rows, {}, 1));
}
