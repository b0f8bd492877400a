// The global stage: CMA-ES on known functions, reproducibility from the
// seed, independence from the evaluation schedule, and the motion score.
#include <doctest/doctest.h>

#include <atomic>
#include <mutex>
#include <thread>

#include "engine/search/cmaes.h"
#include "engine/search/global_search.h"
#include "engine/search/initial_guess.h"
#include "engine/pipeline/search_score.h"

using namespace jumpsweep;
using namespace jumpsweep::search;

namespace {

// Minimizes f from `x0` with CMA-ES; returns the best value and the evaluations.
template <typename F>
std::pair<double, int> Minimize(F f, Eigen::VectorXd x0, double sigma, uint64_t seed, int budget) {
  Cmaes es(x0, sigma, seed);
  double best = INFINITY;
  int evals = 0;
  std::vector<double> fit(es.lambda());
  while (es.stop() == SearchStop::kNone && evals < budget) {
    const auto& pop = es.Ask();
    for (int k = 0; k < es.lambda(); ++k) {
      fit[k] = f(pop[k]);
      best = std::min(best, fit[k]);
    }
    es.Tell(fit);
    evals += es.lambda();
  }
  return {best, evals};
}

double Rosenbrock(const Eigen::VectorXd& x) {
  double s = 0;
  for (int i = 0; i + 1 < x.size(); ++i) {
    s += 100 * std::pow(x(i + 1) - x(i) * x(i), 2) + std::pow(1 - x(i), 2);
  }
  return s;
}

}  // namespace

TEST_CASE("CMA-ES converges on an ill-conditioned ellipsoid and on Rosenbrock") {
  const int n = 10;
  auto ellipsoid = [&](const Eigen::VectorXd& x) {
    double s = 0;
    for (int i = 0; i < n; ++i) s += std::pow(1e6, i / (n - 1.0)) * x(i) * x(i);
    return s;
  };
  const auto [e, e_evals] = Minimize(ellipsoid, Eigen::VectorXd::Constant(n, 1.0), 0.5, 7, 100000);
  MESSAGE("ellipsoid (cond 1e6, n 10): " << e << " after " << e_evals << " evaluations");
  CHECK(e < 1e-8);
  // Hansen's reported cost on this function is ~6000 evaluations for n = 10;
  // far more would mean the covariance update is broken.
  CHECK(e_evals < 15000);
  const auto [r, r_evals] = Minimize(Rosenbrock, Eigen::VectorXd::Zero(n), 0.5, 11, 100000);
  MESSAGE("Rosenbrock (n 10): " << r << " after " << r_evals << " evaluations");
  CHECK(r < 1e-8);
}

TEST_CASE("CMA-ES's tol_fun stop looks back Hansen's window, or tol_fun_generations") {
  // A flat fitness never improves: the stop comes once the history is one
  // generation longer than the window, 10 + ceil(30 n / lambda) by default.
  const auto generations_to_stop = [](int lambda, int window) {
    CmaesOptions opt;
    opt.lambda = lambda;
    opt.tol_fun_generations = window;
    Cmaes es(Eigen::VectorXd::Zero(15), 0.5, 3, opt);
    std::vector<double> flat(es.lambda(), 1.0);
    while (es.stop() == SearchStop::kNone && es.generation() < 1000) {
      es.Ask();
      es.Tell(flat);
    }
    CHECK(es.stop() == SearchStop::kTolFun);
    return es.generation();
  };
  CHECK(generations_to_stop(24, 0) == 10 + 19 + 1);  // ceil(450 / 24) = 19
  CHECK(generations_to_stop(768, 0) == 10 + 1 + 1);
  CHECK(generations_to_stop(768, 50) == 51);
  CHECK(generations_to_stop(24, 5) == 6);
}

TEST_CASE("the same seed gives the same search, another seed another one") {
  auto sphere = [](const Eigen::VectorXd& x) { return x.squaredNorm(); };
  Cmaes a(Eigen::VectorXd::Constant(5, 1.0), 0.3, 42), b(Eigen::VectorXd::Constant(5, 1.0), 0.3, 42),
      c(Eigen::VectorXd::Constant(5, 1.0), 0.3, 43);
  std::vector<double> fa(a.lambda()), fb(b.lambda()), fc(c.lambda());
  for (int g = 0; g < 20; ++g) {
    const auto pa = a.Ask(), pb = b.Ask(), pc = c.Ask();
    for (int k = 0; k < a.lambda(); ++k) fa[k] = sphere(pa[k]), fb[k] = sphere(pb[k]), fc[k] = sphere(pc[k]);
    a.Tell(fa), b.Tell(fb), c.Tell(fc);
  }
  CHECK(a.mean() == b.mean());  // bit for bit
  CHECK(a.sigma() == b.sigma());
  CHECK(a.mean() != c.mean());
}

TEST_CASE("the normal variates are standard normal") {
  Rng rng(1);
  const int n = 200000;
  double sum = 0, sq = 0;
  int within1 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = rng.Normal();
    sum += z, sq += z * z;
    within1 += std::abs(z) < 1;
  }
  CHECK(std::abs(sum / n) < 0.01);
  CHECK(std::abs(sq / n - 1) < 0.01);
  CHECK(within1 / double(n) == doctest::Approx(0.6827).epsilon(0.01));
}

TEST_CASE("a seeded global search of a jump reproduces itself on any number of threads") {
  // An unreachable rule (exactly two jumps) makes the strict feasibility-first
  // fitness flat (a constant violation of 1) where the motion jumps once, so
  // CMA-ES stops on tol_fun and restarts within the budget.
  const RunSpec spec = ResolveRunSpec({{"robot", "biarticular"}, {"search.evaluations", 1200},
                                       {"search.penalty", 0}, {"search.popsize", 12},
                                       {"limits.jumps", 2}});
  const ScoreContext ctx(spec);
  const GlobalSearchResult a = GlobalSearchOf(spec, ctx, 123);
  const GlobalSearchResult b = GlobalSearchOf(spec, ctx, 123, [](int n, const std::function<void(int)>& fn) {
    std::vector<std::thread> ts;  // every candidate on its own thread, in reverse order
    for (int i = n - 1; i >= 0; --i) ts.emplace_back(fn, i);
    for (auto& t : ts) t.join();
  });
  const GlobalSearchResult c = GlobalSearchOf(spec, ctx, 124);
  REQUIRE(a.restarts.size() >= 2);
  CHECK(spec.search.rounds == 4);  // the default: four rounds, each its own budget
  CHECK(a.evaluations <= 4 * 1200);
  CHECK(a.restarts.back().round == 3);
  CHECK(a.evaluations == b.evaluations);
  REQUIRE(a.restarts.size() == b.restarts.size());
  for (size_t r = 0; r < a.restarts.size(); ++r) {
    CHECK(a.restarts[r].best.x == b.restarts[r].best.x);
    CHECK(a.restarts[r].best.score.fitness == b.restarts[r].best.score.fitness);
  }
  CHECK(a.best.x != c.best.x);
  // The best candidate (its clamped point) is what a fresh simulation of it says.
  const MotionScore again = ScoreMotion(ctx, a.best.x);
  CHECK(again.feasible == a.best.score.feasible);
  CHECK(again.performance == a.best.score.performance);
  CHECK(again.violation == a.best.score.violation);
}

TEST_CASE("the score: strictly feasible first, or a graded penalty") {
  const RunSpec spec = ResolveRunSpec({{"robot", "conventional"}, {"search.penalty", 0}});
  const ScoreContext ctx(spec);
  const auto linear = MakeInitialGuess(InitialGuess::kLinear, spec.sim.layout, spec.sim.q_start, spec.sim.q_final);
  const MotionScore s = ScoreMotion(ctx, linear);  // never leaves the ground: 0 jumps
  CHECK_FALSE(s.feasible);
  CHECK(s.violation >= 1);
  CHECK(s.fitness >= kInfeasibleOffset);
  // Outside the joint limits: the clamped motion plus the distance.
  auto out = linear;
  out[spec.sim.layout.num_free] = 0.5;  // knee above its upper limit 0
  auto clamped = out;
  clamped[spec.sim.layout.num_free] = 0.0;
  CHECK(ScoreMotion(ctx, out).fitness == doctest::Approx(ScoreMotion(ctx, clamped).fitness + 0.5));
  // With a penalty of 3 m per unit of violation: -J_perf + 3 violation.
  const ScoreContext pen(ResolveRunSpec({{"robot", "conventional"}, {"search.penalty", 3}}));
  const MotionScore p = ScoreMotion(pen, linear);
  CHECK(p.fitness == doctest::Approx(-p.performance + 3 * p.violation));
  CHECK(p.violation == s.violation);
}

TEST_CASE("with a penalty the search still keeps only feasible motions as its best") {
  const RunSpec spec = ResolveRunSpec({{"search.rounds", 1}, {"robot", "conventional"}, {"search.evaluations", 1200}});
  REQUIRE(spec.search.penalty > 0);
  const ScoreContext ctx(spec);
  const GlobalSearchResult r = GlobalSearchOf(spec, ctx, 5);
  REQUIRE(r.best.score.feasible);
  CHECK(ScoreMotion(ctx, r.best.x).feasible);
  for (size_t i = 1; i < r.progress.size(); ++i) {
    CHECK(r.progress[i].performance > r.progress[i - 1].performance);
    CHECK(r.progress[i].evaluations >= r.progress[i - 1].evaluations);
  }
  REQUIRE_FALSE(r.progress.empty());
  CHECK(r.progress.back().performance == r.best.score.performance);
}

TEST_CASE("a restart's history holds its earlier feasible bests, oldest first, improving") {
  const RunSpec spec = ResolveRunSpec({{"search.rounds", 1}, {"robot", "conventional"}, {"search.evaluations", 1200}});
  const ScoreContext ctx(spec);
  const GlobalSearchResult r = GlobalSearchOf(spec, ctx, 5);
  int with_history = 0;
  for (const RestartRecord& rec : r.restarts) {
    CHECK(static_cast<int>(rec.history.size()) <= kHistory);
    with_history += !rec.history.empty();
    for (size_t i = 0; i < rec.history.size(); ++i) {
      const Candidate& c = rec.history[i];
      CHECK(c.score.feasible);
      CHECK(ScoreMotion(ctx, c.x).performance == c.score.performance);  // its stored point
      const double next = i + 1 < rec.history.size() ? rec.history[i + 1].score.performance
                                                     : rec.best.score.performance;
      CHECK(next > c.score.performance);
    }
  }
  CHECK(with_history > 0);  // not vacuous
}

TEST_CASE("search.verify: only motions the final judge accepts become bests, on any number of threads") {
  // No touchdown or drift margin: the search's ladder (h, h/8) ranks
  // feasible what the final judge (h..h/64) rejects, and the verification
  // must catch it.
  const RunSpec spec = ResolveRunSpec({{"search.rounds", 1}, {"robot", "conventional"}, {"search.evaluations", 2400},
                                       {"search.touchdown_margin", 0}, {"search.drift_margin", 0},
                                       {"search.verify", 2},
                                       {"search.scout", 0}});  // scouts are judged at h alone
  const ScoreContext ctx(spec);
  REQUIRE(ctx.final_judge);
  const ScoreContext final_ctx(spec, FinalLadder());
  // Seed 2: since model version 5 (the take-off state is no approach) the
  // two ladders rarely disagree here; of seeds 1-12 only 2 and 6 have a
  // rejected candidate (one each).
  const GlobalSearchResult a = GlobalSearchOf(spec, ctx, 2);
  const GlobalSearchResult b = GlobalSearchOf(spec, ctx, 2, [](int n, const std::function<void(int)>& fn) {
    std::vector<std::thread> ts;
    for (int i = n - 1; i >= 0; --i) ts.emplace_back(fn, i);
    for (auto& t : ts) t.join();
  });
  REQUIRE(a.best.score.feasible);
  CHECK(a.best.x == b.best.x);
  int verified = 0, rejected = 0;
  for (size_t r = 0; r < a.restarts.size(); ++r) {
    const RestartRecord& rec = a.restarts[r];
    CHECK(rec.verified == b.restarts[r].verified);
    CHECK(rec.rejected <= rec.verified);
    verified += rec.verified;
    rejected += rec.rejected;
    if (rec.best.score.feasible) CHECK(ScoreMotion(final_ctx, rec.best.x).feasible);
    for (const Candidate& c : rec.history) CHECK(ScoreMotion(final_ctx, c.x).feasible);
  }
  CHECK(verified > 0);
  // Not vacuous: the search's ladder ranked feasible some candidates that the
  // final judge rejected.
  MESSAGE(verified << " verified, " << rejected << " rejected");
  CHECK(rejected > 0);
}

TEST_CASE("the countermovement guess: the deepest squat over the foot, then extend; restart 0") {
  for (const char* robot : {"conventional", "biarticular"}) {
    for (const char* masses : {"paper", "V"}) {
      CAPTURE(robot);
      CAPTURE(masses);
      const RunSpec spec = ResolveRunSpec({{"robot", robot}, {"masses", masses}});
      const SplineLayout& layout = spec.sim.layout;
      const int F = layout.num_free;
      const std::vector<double> x =
          CountermovementGuess(spec.Model(), layout, spec.sim.q_start, spec.sim.q_final);
      REQUIRE(static_cast<int>(x.size()) == 3 * F);
      const std::vector<double> hold =
          MakeInitialGuess(InitialGuess::kHoldExtend, layout, spec.sim.q_start, spec.sim.q_final);
      for (int i = 0; i < F; ++i) {
        if (i < F / 2) {
          CHECK(x[i] == kJointUpper[0]);
          CHECK(x[F + i] == kJointLower[1]);
          // The ankle puts the COM where q_start has it along the foot.
          CHECK(FlatFootComOffset(spec.Model(), {x[i], x[F + i], x[2 * F + i]}) ==
                doctest::Approx(FlatFootComOffset(spec.Model(), spec.sim.q_start)).epsilon(1e-9));
        } else {
          for (int j = 0; j < 3; ++j) CHECK(x[j * F + i] == hold[j * F + i]);  // then extend
        }
      }
    }
  }
  // search.countermovement = 1: restart 0 starts there, hold-extend moves to restart 1.
  const RunSpec spec = ResolveRunSpec({{"search.rounds", 1}, {"search.countermovement", 1}, {"search.evaluations", 96},
                                       {"search.restart_budget", 24}, {"search.popsize", 12},
                                       {"search.population_growth", 1}, {"search.scout", 0},
                                       {"search.restarts", "ipop"}});
  const GlobalSearchResult r = GlobalSearchOf(spec, ScoreContext(spec), 7);
  REQUIRE(r.restarts.size() >= 4);
  CHECK(r.restarts[0].start == "countermovement");
  CHECK(r.restarts[1].start == "hold-extend");
  CHECK(r.restarts[2].start == "sequenced");
  CHECK(r.restarts[3].start == "linear");
  const RunSpec plain =
      ResolveRunSpec({{"search.rounds", 1}, {"search.evaluations", 24}, {"search.popsize", 12}, {"search.scout", 0}});
  CHECK(GlobalSearchOf(plain, ScoreContext(plain), 7).restarts[0].start == "hold-extend");
  // With the scouts (the default) restart 0 refines their best, hold-extend is restart 1.
  const RunSpec scouted = ResolveRunSpec({{"search.rounds", 1}, {"search.evaluations", 48}, {"search.popsize", 12}});
  const GlobalSearchResult sr = GlobalSearchOf(scouted, ScoreContext(scouted), 7);
  REQUIRE(sr.restarts.size() >= 25);
  CHECK(sr.restarts[0].start == "squat");
  CHECK(sr.restarts[24].start == "scouts");
}

namespace {

// A search problem of the default run's shape with a synthetic fitness:
// every coordinate wants to sit on its box's upper face (as the tallest jumps'
// hip points do), and every point scored is recorded.
struct FaceProblem {
  RunSpec spec = ResolveRunSpec({{"search.rounds", 1}});  // one round unless a case says more
  ScoreContext ctx{spec};
  SearchProblem problem{spec.sim.layout, spec.sim.q_start, spec.sim.q_final, spec.Model(), ctx.box, {}};
  std::vector<std::vector<double>> seen;
  Fitness fitness{[this](const std::vector<double>& x) {
                    seen.push_back(x);
                    double gap = 0, outside = 0;
                    for (size_t i = 0; i < x.size(); ++i) {
                      const double c = std::clamp(x[i], ctx.box.lower[i], ctx.box.upper[i]);
                      gap += ctx.box.upper[i] - c;
                      outside += std::abs(x[i] - c);
                    }
                    return RankMotion(true, -gap, 0, outside, 3);
                  },
                  {}};
};

}  // namespace

TEST_CASE("search.stagnation_m ends a restart that stops gaining, and the budget goes on") {
  FaceProblem f;
  SearchSettings g = f.spec.search;
  g.evaluations = 24 * 200;
  g.stagnation_m = 1e9;  // any window gains less
  g.stagnation_generations = 5;
  const GlobalSearchResult r = GlobalSearch(g, f.problem, f.fitness, 3);
  REQUIRE(r.restarts.size() >= 2);
  CHECK(r.restarts[0].stop == SearchStop::kStagnation);
  CHECK(r.restarts[0].generations == 6);
  g.stagnation_m = 0;  // off: restart 0 runs until its own criteria or the budget
  const GlobalSearchResult off = GlobalSearch(g, f.problem, f.fitness, 3);
  CHECK(off.restarts[0].stop != SearchStop::kStagnation);
}

TEST_CASE("search.restarts = bipop interleaves large and small restarts by evaluations spent") {
  FaceProblem f;
  SearchSettings g = f.spec.search;
  g.evaluations = 24 * 400;
  g.stagnation_m = 1e9;
  g.stagnation_generations = 10;
  g.restarts = SearchSettings::Restarts::kBipop;
  const GlobalSearchResult r = GlobalSearch(g, f.problem, f.fitness, 3);
  REQUIRE(r.restarts.size() >= 4);
  int64_t small = 0, large = 0;
  for (const RestartRecord& rec : r.restarts) {
    CAPTURE(rec.restart);
    // Each restart's regime is the one that had spent fewer evaluations.
    const bool is_small = rec.regime == RestartRecord::Regime::kSmall;
    CHECK(is_small == (rec.restart > 0 && small < large));
    CHECK(rec.regime != RestartRecord::Regime::kNone);
    (is_small ? small : large) += rec.evaluations;
    if (is_small) {
      CHECK(rec.lambda <= r.restarts[0].lambda * (1 << rec.restart));
      CHECK(rec.sigma <= g.sigma0);
      CHECK(rec.sigma > g.sigma0 / 100);
    }
  }
  CHECK(small > 0);
  CHECK(r.restarts[0].lambda == 24);
  CHECK(r.restarts[1].regime == RestartRecord::Regime::kSmall);
  // bipop-best: a small restart starts at the best feasible point so far.
  g.restarts = SearchSettings::Restarts::kBipopBest;
  const GlobalSearchResult b = GlobalSearch(g, f.problem, f.fitness, 3);
  CHECK(b.restarts[1].start == "best");
}

TEST_CASE("search.restarts = refine: each restart after the first starts at the best feasible point") {
  FaceProblem f;
  SearchSettings g = f.spec.search;
  g.scout = 0;
  g.evaluations = 24 * 60;
  g.restart_budget = 24 * 5;
  g.restarts = SearchSettings::Restarts::kRefine;
  const GlobalSearchResult r = GlobalSearch(g, f.problem, f.fitness, 3);
  REQUIRE(r.restarts.size() >= 3);
  CHECK(r.restarts[0].start == "hold-extend");
  CHECK(r.restarts[0].sigma == g.sigma0);
  REQUIRE(r.restarts[0].evaluations == g.restart_budget);
  // The best after each restart is where the next one's first generation
  // lies, within a few steps of refine_sigma.
  Candidate best = r.restarts[0].best;
  for (size_t k = 1; k < r.restarts.size(); ++k) {
    const RestartRecord& rk = r.restarts[k];
    CAPTURE(k);
    CHECK(rk.start == "best");
    CHECK(rk.sigma == g.refine_sigma);
    CHECK(rk.lambda == g.popsize);
    REQUIRE(rk.evaluations == g.restart_budget);
    REQUIRE(f.seen.size() >= (k + 1) * g.restart_budget);
    double far = 0;
    for (int i = 0; i < g.popsize; ++i) {
      const std::vector<double>& x = f.seen[k * g.restart_budget + i];
      for (size_t c = 0; c < x.size(); ++c) far = std::max(far, std::abs(x[c] - best.x[c]));
    }
    CHECK(far < 0.2);
    if (Better(rk.best.score, best.score)) best = rk.best;
  }
  CHECK(r.best.x == best.x);
  // The face problem's optimum is a corner: restarts from the best gain on
  // restart 0.
  CHECK(r.best.score.fitness < r.restarts[0].best.score.fitness);
}

TEST_CASE("search.bounds = transform: every point scored lies in the box, and faces are reached") {
  FaceProblem f;
  SearchSettings g = f.spec.search;
  g.evaluations = 24 * 100;
  g.bounds = SearchSettings::Bounds::kTransform;
  const GlobalSearchResult r = GlobalSearch(g, f.problem, f.fitness, 3);
  int on_face = 0;
  for (const auto& x : f.seen) {
    for (size_t i = 0; i < x.size(); ++i) {
      REQUIRE(x[i] >= f.ctx.box.lower[i]);
      REQUIRE(x[i] <= f.ctx.box.upper[i]);
      on_face += f.ctx.box.upper[i] - x[i] < 1e-6;
    }
  }
  CHECK(on_face > 0);
  // The clamp's points leave the box (and are ranked with the distance).
  f.seen.clear();
  g.bounds = SearchSettings::Bounds::kPenalty;
  GlobalSearch(g, f.problem, f.fitness, 3);
  bool outside = false;
  for (const auto& x : f.seen) {
    for (size_t i = 0; i < x.size(); ++i) outside = outside || x[i] > f.ctx.box.upper[i];
  }
  CHECK(outside);
  CHECK(r.best.score.performance > -1e-3);  // the faces found: gap below 1 mm-rad in all
}

TEST_CASE("search.scout: descents at h from squat-first means, raced, then restart 0 refines their best") {
  FaceProblem f;
  SearchSettings g = f.spec.search;
  g.evaluations = 24 * 60;
  g.scout = 2.5;  // 3600 evaluations at h
  g.scouts = 8;
  g.scout_rung = 24 * 3;
  // The face problem at `scale`: the scouts rank with their own (x10), so
  // that their scores cannot be mistaken for the search's.
  const auto face = [&f](const std::vector<double>& x, double scale) {
    double gap = 0, outside = 0;
    for (size_t i = 0; i < x.size(); ++i) {
      const double c = std::clamp(x[i], f.ctx.box.lower[i], f.ctx.box.upper[i]);
      gap += f.ctx.box.upper[i] - c;
      outside += std::abs(x[i] - c);
    }
    return RankMotion(true, -scale * gap, 0, scale * outside, 3);
  };
  std::atomic<int> scouted{0};
  std::vector<std::vector<double>> scout_seen;
  std::mutex m;
  f.fitness.scout = [&](const std::vector<double>& x) {
    ++scouted;
    {
      std::lock_guard<std::mutex> lock(m);
      scout_seen.push_back(x);
    }
    return face(x, 10);
  };
  f.seen.clear();
  const GlobalSearchResult r = GlobalSearch(g, f.problem, f.fitness, 3);
  // The scouts first, all at h, raced: 8 to 72 evaluations, the better 4 to
  // 144, 2 to 288, the last until the scouts' budget is spent.
  const int descents = 8;
  REQUIRE(r.restarts.size() > descents);
  std::vector<int64_t> spent;
  for (int d = 0; d < descents; ++d) {
    const RestartRecord& s = r.restarts[d];
    CHECK(s.regime == RestartRecord::Regime::kScout);
    CHECK(s.restart == d);
    CHECK(s.start == "squat");
    CHECK(s.sigma == g.scout_sigma);
    CHECK(s.lambda == g.popsize);
    spent.push_back(s.evaluations);
  }
  CHECK(r.restarts[descents].regime != RestartRecord::Regime::kScout);
  std::sort(spent.begin(), spent.end());
  CHECK(spent == std::vector<int64_t>{72, 72, 72, 72, 144, 144, 288, spent[7]});
  CHECK(r.scout_evaluations <= 3600);
  CHECK(r.scout_evaluations > 3600 - g.popsize);
  CHECK(scouted == r.scout_evaluations);
  CHECK(static_cast<int64_t>(f.seen.size()) == r.evaluations);  // the search's own judge otherwise
  // A squat-first mean: the countermovement guess's squat (hip and knee on
  // their limits) in the first half of each joint's points; the first
  // generation is sampled around it.
  const auto squat = CountermovementGuess(f.problem.model, f.problem.layout, f.problem.q_start,
                                          f.problem.q_final);
  const int F = f.problem.layout.num_free;
  CHECK(squat[0] == f.ctx.box.upper[0]);
  CHECK(squat[F] == f.ctx.box.lower[F]);
  for (int k = 0; k < g.popsize; ++k) CHECK(std::abs(scout_seen[k][0] - squat[0]) < 2.0);
  // Restart 0 starts from the scouts' best with the refining step; the
  // search's best is one of its own restarts' (the scouts' scores, x10, are
  // another scale), and the polish takes no scout.
  const RestartRecord& refine = r.restarts[descents];
  CHECK(refine.restart == 0);
  CHECK(refine.start == "scouts");
  CHECK(refine.sigma == g.refine_sigma);
  bool own = false;
  for (size_t i = descents; i < r.restarts.size(); ++i) own = own || r.restarts[i].best.x == r.best.x;
  CHECK(own);
  for (const RestartRecord* d : DistinctBest(r, 8)) CHECK(d->regime != RestartRecord::Regime::kScout);
  // The same for any schedule of the evaluations.
  f.fitness.score = [&](const std::vector<double>& x) { return face(x, 1); };
  const auto threads = [](int n, const std::function<void(int)>& fn) {
    std::vector<std::thread> t;
    for (int i = 0; i < n; ++i) t.emplace_back(fn, i);
    for (auto& x : t) x.join();
  };
  const GlobalSearchResult p = GlobalSearch(g, f.problem, f.fitness, 3, threads);
  REQUIRE(p.restarts.size() == r.restarts.size());
  for (size_t i = 0; i < r.restarts.size(); ++i) CHECK(p.restarts[i].best.x == r.restarts[i].best.x);
  CHECK(p.best.x == r.best.x);
  // One scout runs until it stops: here until the budget is spent.
  g.scouts = 1;
  const GlobalSearchResult one = GlobalSearch(g, f.problem, f.fitness, 3);
  CHECK(one.restarts[0].evaluations > 3600 - g.popsize);
  CHECK(one.restarts[1].start == "scouts");
  // scout_rung 0: the budget / (2.5 scouts), so 8 scouts' first rung is 180
  // evaluations (7 generations of 24: 168).
  g.scouts = 8;
  g.scout_rung = 0;
  const GlobalSearchResult derived = GlobalSearch(g, f.problem, f.fitness, 3);
  int64_t least = INT64_MAX;
  for (int d = 0; d < 8; ++d) least = std::min(least, derived.restarts[d].evaluations);
  CHECK(least == 168);
  // Off (the default): no scouts.
  g.scout = 0;
  CHECK(GlobalSearch(g, f.problem, f.fitness, 3).restarts[0].regime != RestartRecord::Regime::kScout);
}

TEST_CASE("search.rounds: independent rounds, each its scouts' race and its restarts; round 0 a one-round search's") {
  FaceProblem f;
  SearchSettings g = f.spec.search;
  g.evaluations = 24 * 20;
  g.scout = 2.0;  // 960 evaluations at h a round
  g.scouts = 4;
  g.scout_rung = 24 * 2;
  f.fitness.scout = f.fitness.score;
  const GlobalSearchResult one = GlobalSearch(g, f.problem, f.fitness, 5);
  g.rounds = 3;
  const GlobalSearchResult three = GlobalSearch(g, f.problem, f.fitness, 5);
  // Round 0 is the one-round search, record by record.
  REQUIRE(three.restarts.size() > one.restarts.size());
  for (size_t i = 0; i < one.restarts.size(); ++i) {
    CAPTURE(i);
    CHECK(three.restarts[i].round == 0);
    CHECK(three.restarts[i].restart == one.restarts[i].restart);
    CHECK(three.restarts[i].evaluations == one.restarts[i].evaluations);
    CHECK(three.restarts[i].best.x == one.restarts[i].best.x);
  }
  // Each round: its scouts (restart 0..3), then restart 0 from their best,
  // its budgets its own; the rounds' streams differ.
  std::vector<int64_t> evaluations(3, 0), scout_evaluations(3, 0);
  std::vector<const RestartRecord*> first_scout(3, nullptr);
  int last_round = 0;
  for (size_t i = 0; i < three.restarts.size(); ++i) {
    const RestartRecord& rec = three.restarts[i];
    CAPTURE(i);
    REQUIRE(rec.round >= last_round);  // in round order
    if (rec.round != last_round || i == 0) {
      CHECK(rec.regime == RestartRecord::Regime::kScout);
      CHECK(rec.restart == 0);
      first_scout[rec.round] = &rec;
      REQUIRE(i + 4 < three.restarts.size());
      CHECK(three.restarts[i + 4].start == "scouts");
      CHECK(three.restarts[i + 4].restart == 0);
    }
    last_round = rec.round;
    (rec.regime == RestartRecord::Regime::kScout ? scout_evaluations : evaluations)[rec.round] += rec.evaluations;
  }
  CHECK(last_round == 2);
  for (int k = 0; k < 3; ++k) {
    CAPTURE(k);
    CHECK(evaluations[k] <= g.evaluations);
    CHECK(evaluations[k] > g.evaluations - g.popsize);
    CHECK(scout_evaluations[k] <= 960);
    CHECK(scout_evaluations[k] > 960 - g.popsize);
  }
  CHECK(three.evaluations == evaluations[0] + evaluations[1] + evaluations[2]);
  CHECK(three.scout_evaluations == scout_evaluations[0] + scout_evaluations[1] + scout_evaluations[2]);
  CHECK(first_scout[1]->best.x != first_scout[0]->best.x);
  CHECK(first_scout[2]->best.x != first_scout[1]->best.x);
  // The run's best is the best over every round's restarts (not scouts),
  // and the progress counts every round's evaluations.
  for (const RestartRecord& rec : three.restarts) {
    if (rec.regime != RestartRecord::Regime::kScout) CHECK_FALSE(Better(rec.best.score, three.best.score));
  }
  CHECK_FALSE(Better(one.best.score, three.best.score));
  for (size_t i = 1; i < three.progress.size(); ++i) {
    CHECK(three.progress[i].evaluations > three.progress[i - 1].evaluations);
  }
  // The same for any schedule of the evaluations.
  const auto threads = [](int n, const std::function<void(int)>& fn) {
    std::vector<std::thread> t;
    for (int i = 0; i < n; ++i) t.emplace_back(fn, i);
    for (auto& x : t) x.join();
  };
  FaceProblem q;
  q.fitness.scout = q.fitness.score = [&f](const std::vector<double>& x) {
    double gap = 0, outside = 0;
    for (size_t i = 0; i < x.size(); ++i) {
      const double c = std::clamp(x[i], f.ctx.box.lower[i], f.ctx.box.upper[i]);
      gap += f.ctx.box.upper[i] - c;
      outside += std::abs(x[i] - c);
    }
    return RankMotion(true, -gap, 0, outside, 3);
  };
  const GlobalSearchResult p = GlobalSearch(g, q.problem, q.fitness, 5, threads);
  REQUIRE(p.restarts.size() == three.restarts.size());
  for (size_t i = 0; i < p.restarts.size(); ++i) CHECK(p.restarts[i].best.x == three.restarts[i].best.x);
  CHECK(p.best.x == three.best.x);
}

TEST_CASE("the lazy ladder: the same search, bit for bit, with fewer candidates judged at h/8") {
  const RunSpec spec = ResolveRunSpec(
      {{"search.rounds", 1}, {"search.evaluations", 2400}, {"search.scout", 1}, {"seed", 3}});
  ScoreContext ctx(spec);
  const SearchProblem problem{spec.sim.layout, spec.sim.q_start, spec.sim.q_final, spec.Model(), ctx.box, {}};
  std::atomic<int> plain_calls{0}, lazy_calls{0};
  Fitness plain{[&](const std::vector<double>& x) {
                  ++plain_calls;
                  return ScoreMotion(ctx, x);
                },
                {},
                [&](const std::vector<double>& x) { return ScoreAtH(ctx, x); },
                {}};
  Fitness lazy = plain;
  lazy.score = [&](const std::vector<double>& x) { return ScoreMotion(ctx, x); };
  lazy.bound = [&](const std::vector<double>& x) {
    Fitness::Bounded b = BoundMotion(ctx, x);
    b.ladder = [&lazy_calls, go = b.ladder] {
      ++lazy_calls;
      return go();
    };
    return b;
  };
  const auto threads = [](int n, const std::function<void(int)>& fn) {
    std::vector<std::thread> t;
    for (int i = 0; i < n; ++i) t.emplace_back(fn, i);
    for (auto& x : t) x.join();
  };
  const GlobalSearchResult a = GlobalSearch(spec.search, problem, plain, 3);
  const int plain_judged = plain_calls.load();
  for (const bool parallel : {false, true}) {
    INFO("parallel " << parallel);
    lazy_calls = 0;
    const GlobalSearchResult b = parallel ? GlobalSearch(spec.search, problem, lazy, 3, threads)
                                          : GlobalSearch(spec.search, problem, lazy, 3);
    REQUIRE(a.restarts.size() == b.restarts.size());
    for (size_t i = 0; i < a.restarts.size(); ++i) {
      CHECK(a.restarts[i].best.x == b.restarts[i].best.x);
      CHECK(a.restarts[i].best.score.fitness == b.restarts[i].best.score.fitness);
      CHECK(a.restarts[i].evaluations == b.restarts[i].evaluations);
      CHECK(a.restarts[i].generations == b.restarts[i].generations);
      CHECK(a.restarts[i].stop == b.restarts[i].stop);
      REQUIRE(a.restarts[i].history.size() == b.restarts[i].history.size());
      for (size_t k = 0; k < a.restarts[i].history.size(); ++k) {
        CHECK(a.restarts[i].history[k].x == b.restarts[i].history[k].x);
      }
    }
    CHECK(a.best.x == b.best.x);
    REQUIRE(a.progress.size() == b.progress.size());
    for (size_t i = 0; i < a.progress.size(); ++i) {
      CHECK(a.progress[i].evaluations == b.progress[i].evaluations);
      CHECK(a.progress[i].performance == b.progress[i].performance);
    }
    // Once a restart's best is feasible, some candidates stop at h.
    REQUIRE(a.best.score.feasible);
    CHECK(lazy_calls.load() < plain_judged);
    MESSAGE("judged on the ladder: " << lazy_calls.load() << " of " << plain_judged);
  }
  // The run's own search (GlobalSearchOf) is lazy by default and the same.
  ScoreContext off(spec);
  off.lazy_ladder = false;
  const GlobalSearchResult on_result = GlobalSearchOf(spec, ctx, 3), off_result = GlobalSearchOf(spec, off, 3);
  CHECK(on_result.best.x == off_result.best.x);
  CHECK(on_result.best.x == a.best.x);
}
