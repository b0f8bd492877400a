#include "engine/search/global_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/search/box_transform.h"
#include "engine/search/cmaes.h"
#include "engine/search/initial_guess.h"

namespace jumpsweep::search {
namespace {

// The seed of restart r: splitmix64 of the run's seed and r.
uint64_t RestartSeed(uint64_t seed, int r) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ull * static_cast<uint64_t>(r + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// search.verify: the candidates that the search's ladder ranks feasible and
// that beat `best` (the restart's best so far), up to `count` of them, best
// J_perf first (ties by index), are judged by the final judge, in parallel.
// One that fails it takes its final score (infeasible, ranked by the final
// violation); the others above `best` that were not verified keep their
// rank but may not become a best (`eligible` false).
template <class Runner>
void Verify(const Fitness& fitness, int count, RestartRecord& rec,
            const std::vector<std::vector<double>>& xs, std::vector<MotionScore>& scores,
            std::vector<char>& eligible, const Runner& run_batch) {
  const double bar = rec.best.score.feasible ? rec.best.score.performance : -INFINITY;
  std::vector<int> above;
  for (int k = 0; k < static_cast<int>(scores.size()); ++k) {
    if (scores[k].feasible && scores[k].performance > bar) above.push_back(k);
  }
  std::stable_sort(above.begin(), above.end(),
                   [&](int a, int b) { return scores[a].performance > scores[b].performance; });
  const int verified = std::min<int>(count, above.size());
  std::vector<MotionScore> final_scores(verified);
  run_batch(verified, [&](int i) { final_scores[i] = fitness.verify(xs[above[i]]); });
  rec.verified += verified;
  for (int i = 0; i < static_cast<int>(above.size()); ++i) {
    if (i >= verified) {
      eligible[above[i]] = false;
    } else if (!final_scores[i].feasible) {
      scores[above[i]] = final_scores[i];
      ++rec.rejected;
    }
  }
}


// One restart's generations: CMA-ES until its own stop, the search's budget
// (*spent + lambda > budget), the restart's budget, or stagnation (the best
// fitness gained at most stagnation_m over the last stagnation_generations).
// Each generation is scored by `score` (and verified when `verify` is set),
// the restart's best and its history kept in `rec`; on_feasible hears every
// feasible candidate (the evaluation count it came at, its J_perf).
struct Descent {
  const SearchBox* transform;  // CMA-ES over R^n, folded into this box; null: clamped
  const SearchBox* box;
  std::function<MotionScore(const std::vector<double>&)> score;
  const Fitness* verify;  // search.verify: the final judge's, `verify_count` a generation
  int verify_count;
  int64_t budget;
  int64_t* spent;
  int64_t restart_budget;
  double stagnation_m;
  int stagnation_generations;
  std::function<void(int64_t, double)> on_feasible;
  std::vector<double> best_fitness = {};  // per generation, the best so far (kept when resumed)
  // Fitness::bound: the lazy ladder (empty: every candidate judged by `score`).
  std::function<Fitness::Bounded(const std::vector<double>&)> bound = {};

  // The lazy ladder, once the restart's best is feasible (before, nearly
  // every candidate could replace it, and judging a generation in one batch
  // keeps both cores busy): every candidate is judged at h alone first, and
  // its LadderBound is at most its fitness on the ladder. The ladder then
  // goes on for (a) each candidate that could replace the restart's best
  // (the best's history and the run's progress follow the best): those
  // feasible at h with a higher J_perf; and (b) the others in order of
  // their bound (ties by index), until mu judged candidates rank strictly
  // ahead of every bound left. The mu candidates
  // that CMA-ES recombines, their order, the generation's best fitness and
  // the restart's best are then those that judging every candidate on the
  // ladder gives, bit for bit; a candidate not judged is told its bound (it
  // ranks after those mu) and is not eligible (`judged` false).
  template <class Runner>
  void JudgeLazily(int mu, const RestartRecord& rec, const std::vector<std::vector<double>>& xs,
                   std::vector<MotionScore>& scores, std::vector<char>& judged,
                   const Runner& run_batch) {
    const int lambda = static_cast<int>(xs.size());
    std::vector<Fitness::Bounded> at_h(lambda);
    run_batch(lambda, [&](int k) { at_h[k] = bound(xs[k]); });
    // judged[k]: k is in a batch (every batch is judged before the end).
    std::fill(judged.begin(), judged.end(), false);
    const MotionScore& best = rec.best.score;  // feasible
    std::vector<int> batch;
    for (int k = 0; k < lambda; ++k) {
      const MotionScore& h = at_h[k].at_h;
      if (h.feasible && h.performance > best.performance) batch.push_back(k), judged[k] = true;
    }
    std::vector<int> by_bound(lambda);
    for (int k = 0; k < lambda; ++k) by_bound[k] = k;
    std::stable_sort(by_bound.begin(), by_bound.end(), [&](int a, int b) {
      return LadderBound(at_h[a].at_h) < LadderBound(at_h[b].at_h);
    });
    size_t next = 0;  // by_bound[next]: the lowest bound not yet in a batch
    const auto fill = [&](size_t size) {
      for (; next < by_bound.size() && batch.size() < size; ++next) {
        if (!judged[by_bound[next]]) batch.push_back(by_bound[next]), judged[by_bound[next]] = true;
      }
      while (next < by_bound.size() && judged[by_bound[next]]) ++next;
    };
    // Few batches, each run at once (a batch of a few costly candidates
    // leaves a core idle): the first takes mu + lambda / 4 (in a refinement
    // about 18 of 24 are judged), the next every candidate whose bound does
    // not lie above the mu-th judged fitness, and a third is rarely needed
    // (that fitness only falls as more are judged).
    fill(static_cast<size_t>(mu + lambda / 4));
    std::vector<double> done;  // the judged candidates' fitness
    while (!batch.empty()) {
      run_batch(static_cast<int>(batch.size()), [&](int i) { scores[batch[i]] = at_h[batch[i]].ladder(); });
      for (int k : batch) done.push_back(scores[k].fitness);
      batch.clear();
      if (static_cast<int>(done.size()) < mu) {
        fill(static_cast<size_t>(mu) - done.size());
        continue;
      }
      std::nth_element(done.begin(), done.begin() + (mu - 1), done.end());
      while (next < by_bound.size() && LadderBound(at_h[by_bound[next]].at_h) <= done[mu - 1]) {
        fill(batch.size() + 1);
      }
    }
    for (int k = 0; k < lambda; ++k) {
      if (judged[k]) continue;
      scores[k] = at_h[k].at_h;
      scores[k].feasible = false;
      scores[k].fitness = LadderBound(at_h[k].at_h);
    }
  }

  template <class Runner>
  void Run(Cmaes& es, RestartRecord& rec, const Runner& run_batch) {
    const int n = static_cast<int>(box->lower.size());
    std::vector<std::vector<double>> xs(es.lambda(), std::vector<double>(n));
    std::vector<MotionScore> scores(es.lambda());
    std::vector<double> told(es.lambda());  // the fitness told to CMA-ES
    std::vector<char> eligible(es.lambda(), true);
    while (es.stop() == SearchStop::kNone) {
      if (*spent + es.lambda() > budget) {
        rec.stop = SearchStop::kBudget;
        break;
      }
      if (restart_budget > 0 && rec.evaluations + es.lambda() > restart_budget) {
        rec.stop = SearchStop::kRestartBudget;
        break;
      }
      const auto& pop = es.Ask();
      for (int k = 0; k < es.lambda(); ++k) {
        for (int i = 0; i < n; ++i) xs[k][i] = pop[k](i);
        if (transform) xs[k] = ToBox(*transform, xs[k]);
      }
      if (bound && !verify && rec.best.score.feasible) {
        JudgeLazily(es.mu(), rec, xs, scores, eligible, run_batch);
      } else {
        run_batch(es.lambda(), [&](int k) { scores[k] = score(xs[k]); });
        std::fill(eligible.begin(), eligible.end(), true);
        if (verify) Verify(*verify, verify_count, rec, xs, scores, eligible, run_batch);
      }
      for (int k = 0; k < es.lambda(); ++k) {
        told[k] = scores[k].fitness;
        if (!eligible[k]) continue;
        if (scores[k].feasible && on_feasible) on_feasible(*spent + k + 1, scores[k].performance);
        if (Better(scores[k], rec.best.score)) {
          if (rec.best.score.feasible) {
            rec.history.push_back(rec.best);
            if (static_cast<int>(rec.history.size()) > kHistory) rec.history.erase(rec.history.begin());
          }
          rec.best.score = scores[k];
          rec.best.x = Clamp(*box, xs[k]);
        }
      }
      es.Tell(told);
      *spent += es.lambda();
      rec.evaluations += es.lambda();
      if (stagnation_m > 0) {
        best_fitness.push_back(std::min(best_fitness.empty() ? INFINITY : best_fitness.back(),
                                        *std::min_element(told.begin(), told.end())));
        const size_t G = stagnation_generations;
        if (best_fitness.size() > G &&
            best_fitness[best_fitness.size() - 1 - G] - best_fitness.back() <= stagnation_m) {
          rec.stop = SearchStop::kStagnation;
          break;
        }
      }
    }
  }
};

// A point's mean inside the box spanned by q_start and q_final, widened by
// sigma0 and clipped to the joint limits (rad), uniform from `rng`; the
// other coordinates uniform in their bounds.
void UniformMean(const SearchProblem& p, const SearchSettings& g, Rng& rng, Eigen::VectorXd& mean) {
  const int F = p.layout.num_free, n = static_cast<int>(mean.size());
  for (int i = 0; i < 3 * F; ++i) {
    const int j = i / F;
    const double lo = std::max(std::min(p.q_start[j], p.q_final[j]) - g.sigma0, p.box.lower[i]);
    const double hi = std::min(std::max(p.q_start[j], p.q_final[j]) + g.sigma0, p.box.upper[i]);
    mean(i) = lo + (hi - lo) * rng.Uniform();
  }
  for (int i = 3 * F; i < n; ++i) mean(i) = p.box.lower[i] + (p.box.upper[i] - p.box.lower[i]) * rng.Uniform();
}

// A mean in the box, moved to CMA-ES's space (search.bounds = transform).
void ToSearchSpace(const SearchSettings& g, const SearchBox& box, Eigen::VectorXd& mean) {
  if (g.bounds != SearchSettings::Bounds::kTransform) return;
  const int n = static_cast<int>(mean.size());
  const std::vector<double> y = FromBox(box, std::vector<double>(mean.data(), mean.data() + n));
  for (int i = 0; i < n; ++i) mean(i) = y[i];
}

// What every round of a run shares: its settings, problem and fitness, the
// first restart's population lambda_0, how a generation's candidates are
// run (in any order, on any threads) and when the search began.
struct SearchRun {
  const SearchSettings& g;
  const SearchProblem& p;
  const Fitness& fitness;
  int lambda0;
  const BatchRunner& run_batch;
  std::chrono::steady_clock::time_point start;
};

// The scouts: descents at h alone from squat-first means, raced by
// successive halving. Rung k runs every scout still in the race until it
// has spent scout_rung 2^k evaluations (or stopped by its own criteria or
// stagnation), then the better half (by Better, ties by index) goes on;
// the last one runs until it stops or the scouts' budget is spent. Returns
// the records of the scouts that ran, in index order; *spent counts their
// evaluations.
std::vector<RestartRecord> RaceScouts(const SearchRun& run, uint64_t seed, int64_t* spent) {
  const SearchSettings& g = run.g;
  const SearchProblem& p = run.p;
  const int lambda0 = run.lambda0;
  const SearchBox& box = p.box;
  const int F = p.layout.num_free, n = 3 * F + static_cast<int>(p.design_start.size());
  const int64_t scout_budget = std::llround(g.scout * static_cast<double>(g.evaluations));
  const int64_t scout_rung =
      g.scout_rung > 0 ? g.scout_rung
                       : std::max<int64_t>(lambda0, std::llround(scout_budget / (2.5 * std::max(1, g.scouts))));
  std::vector<RestartRecord> records;
  if (scout_budget <= 0 || g.scouts <= 0 || !run.fitness.scout) return records;
  const std::vector<double> squat = CountermovementGuess(p.model, p.layout, p.q_start, p.q_final);
  struct Scout {
    RestartRecord rec;
    Cmaes es;
    Descent descent;
    // Stopped by its own criteria, stagnation or the budget (not by a rung's cap).
    bool stopped() const { return rec.stop != SearchStop::kNone && rec.stop != SearchStop::kRestartBudget; }
  };
  std::vector<Scout> scouts;
  scouts.reserve(g.scouts);
  for (int d = 0; d < g.scouts; ++d) {
    RestartRecord rec;
    rec.restart = d;
    rec.regime = RestartRecord::Regime::kScout;
    rec.start = "squat";
    rec.best.score.fitness = INFINITY;
    rec.sigma = g.scout_sigma;
    const uint64_t dseed = RestartSeed(seed ^ 0x6A09E667F3BCC909ull, d);
    Eigen::VectorXd mean(n);
    Rng rng(dseed ^ 0x5851F42D4C957F2Dull);
    UniformMean(p, g, rng, mean);
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i < F / 2; ++i) mean(j * F + i) = squat[j * F + i];
    }
    ToSearchSpace(g, box, mean);
    CmaesOptions opt;
    opt.lambda = lambda0;
    opt.tol_fun_generations = g.tol_fun_generations;
    Cmaes es(mean, g.scout_sigma, dseed, opt);
    rec.lambda = es.lambda();
    Descent descent{g.bounds == SearchSettings::Bounds::kTransform ? &box : nullptr, &box,
                    run.fitness.scout, nullptr, 0, scout_budget, spent, 0,
                    kScoutStagnation_m, g.stagnation_generations, {}};
    scouts.push_back({std::move(rec), std::move(es), std::move(descent)});
  }
  std::vector<int> racing(g.scouts);
  for (int d = 0; d < g.scouts; ++d) racing[d] = d;
  for (int64_t cap = scout_rung; !racing.empty() && *spent < scout_budget; cap *= 2) {
    const bool last = racing.size() == 1;
    for (int d : racing) {
      Scout& sc = scouts[d];
      if (sc.stopped()) continue;
      const auto t0 = std::chrono::steady_clock::now();
      sc.rec.stop = SearchStop::kNone;
      sc.descent.restart_budget = last ? 0 : cap;
      sc.descent.Run(sc.es, sc.rec, run.run_batch);
      if (sc.rec.stop == SearchStop::kNone) sc.rec.stop = sc.es.stop();
      sc.rec.generations = sc.es.generation();
      sc.rec.wall_time_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    if (last) break;
    std::stable_sort(racing.begin(), racing.end(),
                     [&](int a, int b) { return Better(scouts[a].rec.best.score, scouts[b].rec.best.score); });
    racing.resize((racing.size() + 1) / 2);
  }
  for (Scout& sc : scouts) {
    if (sc.rec.evaluations > 0) records.push_back(std::move(sc.rec));
  }
  return records;
}

// One round of the global stage (search.rounds): the scouts' race from
// `seed`, then restarts until the round has spent search.evaluations on the
// search's ladder: restart 0 refines the scouts' best, the later ones start
// from the guesses, then uniformly (or, search.restarts refine and
// bipop-best, from the round's best feasible point). Appends the round's
// records to result.restarts (its scouts first), adds its evaluations, and
// keeps result.best and result.progress (whose last point is the best
// feasible J_perf of the run so far).
void Round(const SearchRun& run, int round, uint64_t seed, GlobalSearchResult& result) {
  const SearchSettings& g = run.g;
  const SearchProblem& p = run.p;
  const Fitness& fitness = run.fitness;
  const int lambda0 = run.lambda0;
  const BatchRunner& run_batch = run.run_batch;
  const SplineLayout& layout = p.layout;
  const SearchBox& box = p.box;
  const int F = layout.num_free, n = 3 * F + static_cast<int>(p.design_start.size());
  struct {
    int64_t small_evaluations = 0, large_evaluations = 0, last_large_evaluations = 0;
    int large_restarts = 0, last_large_lambda = 0;
  } bipop;
  int64_t scout_spent = 0, spent = 0;  // this round's evaluations (at h; on the search's ladder)
  const int64_t spent_before = result.evaluations;
  std::vector<RestartRecord> scouts = RaceScouts(run, seed, &scout_spent);
  result.scout_evaluations += scout_spent;
  Candidate scout_best;  // restart 0 refines it
  scout_best.score.fitness = INFINITY;
  for (RestartRecord& sc : scouts) {
    if (Better(sc.best.score, scout_best.score)) scout_best = sc.best;
    sc.round = round;
    result.restarts.push_back(std::move(sc));
  }
  const int shift = scout_best.x.empty() ? 0 : 1;  // restart 0 refines the scouts' best
  Candidate round_best;  // the best of this round's restarts
  round_best.score.fitness = INFINITY;

  for (int r = 0; spent < g.evaluations; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    RestartRecord rec;
    rec.round = round;
    rec.restart = r;
    rec.best.score.fitness = INFINITY;
    const uint64_t rseed = RestartSeed(seed, r);
    Eigen::VectorXd mean(n);
    const int guess_index = r - shift - g.countermovement;  // -1: the countermovement guess
    const bool have_best = !round_best.x.empty() && round_best.score.feasible;
    const bool from_best = g.restarts == SearchSettings::Restarts::kRefine && r > 0 && have_best;
    if (r < shift) {
      rec.start = "scouts";
      for (int i = 0; i < n; ++i) mean(i) = scout_best.x[i];
    } else if (from_best) {
      rec.start = "best";
      for (int i = 0; i < n; ++i) mean(i) = round_best.x[i];
    } else if (guess_index < 3) {
      const InitialGuess guess = guess_index <= 0 ? InitialGuess::kHoldExtend
                                 : guess_index == 1 ? InitialGuess::kSequenced
                                                    : InitialGuess::kLinear;
      rec.start = guess_index < 0 ? "countermovement" : InitialGuessName(guess);
      const auto x0 = guess_index < 0 ? CountermovementGuess(p.model, layout, p.q_start, p.q_final)
                                      : MakeInitialGuess(guess, layout, p.q_start, p.q_final);
      for (int i = 0; i < 3 * F; ++i) mean(i) = x0[i];
      for (size_t d = 0; d < p.design_start.size(); ++d) mean(3 * F + d) = p.design_start[d];
    } else {
      rec.start = "uniform";
      Rng rng(rseed ^ 0x5851F42D4C957F2Dull);
      UniformMean(p, g, rng, mean);
    }
    ToSearchSpace(g, box, mean);
    CmaesOptions opt;
    opt.tol_fun_generations = g.tol_fun_generations;
    double sigma = r < shift || from_best ? g.refine_sigma : g.sigma0;
    int64_t restart_budget = g.restart_budget;
    if (from_best) {
      opt.lambda = lambda0;
    } else if (g.restarts == SearchSettings::Restarts::kIpop ||
               g.restarts == SearchSettings::Restarts::kRefine) {
      opt.lambda = g.population_growth == 2 ? lambda0 << std::min(r, 10) : lambda0;
    } else {
      // BIPOP (Hansen 2009): restart 0 and then whichever regime has spent
      // fewer evaluations. Large: lambda0 2^i, sigma0. Small: lambda0
      // (lambda_large / (2 lambda0))^(U^2), sigma0 10^(-2U), at most half the
      // last large restart's evaluations; kBipopBest starts it at the best
      // feasible point so far.
      const bool small = r > 0 && bipop.small_evaluations < bipop.large_evaluations;
      rec.regime = small ? RestartRecord::Regime::kSmall : RestartRecord::Regime::kLarge;
      if (!small) {
        opt.lambda = lambda0 << std::min(bipop.large_restarts, 10);
        bipop.last_large_lambda = opt.lambda;
      } else {
        Rng rng(rseed ^ 0x2545F4914F6CDD1Dull);
        const double u = rng.Uniform();
        opt.lambda = std::max(
            4, static_cast<int>(std::floor(lambda0 * std::pow(0.5 * bipop.last_large_lambda / lambda0,
                                                                   u * u))));
        sigma = g.sigma0 * std::pow(10.0, -2 * u);
        restart_budget = std::max<int64_t>(opt.lambda, bipop.last_large_evaluations / 2);
        if (g.restarts == SearchSettings::Restarts::kBipopBest && have_best) {
          rec.start = "best";
          for (int i = 0; i < n; ++i) mean(i) = round_best.x[i];
          ToSearchSpace(g, box, mean);
        }
      }
    }
    rec.sigma = sigma;
    Cmaes es(mean, sigma, rseed, opt);
    rec.lambda = es.lambda();
    Descent d{g.bounds == SearchSettings::Bounds::kTransform ? &box : nullptr, &box, fitness.score,
              g.verify > 0 ? &fitness : nullptr, g.verify, g.evaluations, &spent, restart_budget,
              g.stagnation_m, g.stagnation_generations};
    d.bound = fitness.bound;
    d.on_feasible = [&](int64_t evaluations, double performance) {
      if (!result.progress.empty() && performance <= result.progress.back().performance) return;
      const double since_start =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - run.start).count();
      result.progress.push_back({spent_before + evaluations, since_start, performance});
    };
    d.Run(es, rec, run_batch);
    if (rec.stop == SearchStop::kNone) rec.stop = es.stop();
    rec.generations = es.generation();
    rec.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (rec.evaluations == 0) break;  // the budget cannot afford one more generation
    if (rec.regime == RestartRecord::Regime::kSmall) {
      bipop.small_evaluations += rec.evaluations;
    } else {
      bipop.large_evaluations += rec.evaluations;
      bipop.last_large_evaluations = rec.evaluations;
      ++bipop.large_restarts;
    }
    if (Better(rec.best.score, round_best.score)) round_best = rec.best;
    if (Better(rec.best.score, result.best.score)) result.best = rec.best;
    result.restarts.push_back(std::move(rec));
  }
  result.evaluations = spent_before + spent;
}

}  // namespace

GlobalSearchResult GlobalSearch(const SearchSettings& g, const SearchProblem& p, const Fitness& fitness,
                                uint64_t seed, const BatchRunner& for_each) {
  GlobalSearchResult result;
  const int n = 3 * p.layout.num_free + static_cast<int>(p.design_start.size());
  result.best.score.fitness = INFINITY;
  const auto start = std::chrono::steady_clock::now();
  const BatchRunner run_batch = [&](int count, const std::function<void(int)>& fn) {
    if (for_each) {
      for_each(count, fn);
    } else {
      for (int i = 0; i < count; ++i) fn(i);
    }
  };
  const int lambda0 = g.popsize > 0 ? g.popsize : 4 + static_cast<int>(std::floor(3 * std::log(n)));
  const SearchRun run{g, p, fitness, lambda0, run_batch, start};
  for (int round = 0; round < g.rounds; ++round) {
    // Round 0 draws from the run's seed, as a one-round search does; round k > 0
    // from its own seed.
    const uint64_t round_seed = round == 0 ? seed : RestartSeed(seed ^ 0xBB67AE8584CAA73Bull, round);
    Round(run, round, round_seed, result);
  }
  return result;
}

std::vector<const RestartRecord*> DistinctBest(const GlobalSearchResult& result, int count,
                                               double min_distance) {
  std::vector<const RestartRecord*> order;
  for (const auto& r : result.restarts) {
    if (!r.best.x.empty() && r.regime != RestartRecord::Regime::kScout) order.push_back(&r);
  }
  std::stable_sort(order.begin(), order.end(), [](const RestartRecord* a, const RestartRecord* b) {
    return Better(a->best.score, b->best.score);
  });
  std::vector<const RestartRecord*> picked;
  for (const RestartRecord* r : order) {
    if (static_cast<int>(picked.size()) >= count) break;
    bool distinct = true;
    for (const RestartRecord* p : picked) {
      double d = 0;
      for (size_t i = 0; i < r->best.x.size(); ++i) d = std::max(d, std::abs(r->best.x[i] - p->best.x[i]));
      distinct = distinct && d >= min_distance;
    }
    if (distinct) picked.push_back(r);
  }
  return picked;
}

}  // namespace jumpsweep::search
