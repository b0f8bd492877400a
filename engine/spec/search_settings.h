// Settings of the global stage (engine/search/): restarted CMA-ES on the
// double simulation, ranked feasibility first, then the LM polish of its best
// distinct candidates. Plain data: the run spec holds them.
#pragma once

namespace jumpsweep {

struct SearchSettings {
  int evaluations = 16000;   // simulations of the global stage after the scouts (0: none)
  double sigma0 = 0.5;       // initial CMA-ES step size, rad
  int popsize = 24;          // first restart's population (0: 4 + floor(3 ln n) = 12)
  // Each restart's population is the first's times population_growth^r
  // (2: IPOP; 1: every restart the same), and a restart ends after at most
  // restart_budget evaluations (0: only its own stop criteria and the budget).
  int population_growth = 2;
  int restart_budget = 0;
  int polish = 4;            // distinct CMA-ES candidates refined by LM
  // Linearizations of the ridge walk from the best feasible global row
  // (engine/pipeline/walk.h; 0: none).
  int walk = 200;
  double penalty = 3;        // m of fitness per unit of graded violation (0: feasibility first)
  // The steps at which the search judges a candidate (MODEL.md §7-§8): the
  // run's step h only, h and h/8, or the full ladder h, h/2, h/4, h/8. The
  // final judge of every row is always h, h/2, ..., h/64. h and h/8 (9 step-h
  // simulations of work instead of 15) with the margin below finds motions
  // that hold at h/2 and h/4 too (MODEL.md §8 has the measurements).
  enum class Ladder { kH, kHAndFinest, kFull };
  Ladder ladder = Ladder::kHAndFinest;
  // A candidate whose graded violation exceeds this at the coarser steps is
  // not simulated at the finer ones (its violation is extrapolated; 0: always
  // all steps). The final judge always simulates every step.
  double ladder_cutoff = 0.5;
  // The search judges with the torque, velocity, trunk-angle and
  // penetration limits (and the touchdown zone) tightened by this fraction, so that
  // what it finds at its steps holds at the ladder's others too.
  double margin = 0.005;
  // Two rules are tightened further, because a coarse step sees less of
  // them than a fine one (MODEL.md §8): an approach speed (a toe's return
  // from a 1 um lift reads 6e-5 m/s at h/8 and 1.7e-4 m/s at h/64), and the
  // spread of J over the ladder (the search sees h..h/8, the final judge
  // h..h/64). The search judges them against (1 - margin) x the limit, and
  // near misses within touchdown_zone_m / (1 - touchdown_margin) of the
  // ground: a heel swinging past at its closest sampled gap reads 0.13 mm at
  // h, 0.1005 mm at h/8 and 0.093 mm at h/4.
  double touchdown_margin = 0.75;
  double drift_margin = 0.5;
  // Each generation, up to this many candidates that the search's ladder
  // ranks feasible and that would improve the restart's best feasible one
  // are judged again by the final judge (h..h/64, no margins), best first;
  // one that fails it is ranked by its final violation instead, and only a
  // candidate that passes becomes a best (0: none; the margins above are
  // the search's only guard). Each verification is the work of 127 step-h
  // simulations, not counted in `evaluations`.
  int verify = 0;
  // 1: restart 0 starts from the countermovement guess (initial_guess.h),
  // restarts 1-3 from hold-extend, sequenced and linear.
  int countermovement = 0;
  // How CMA-ES meets the joint limits: a sampled point is clamped into the
  // box and ranked with its distance outside it (kPenalty), or CMA-ES
  // searches all of R^n and each point is mapped into the box by a C^1
  // transform that is the identity inside and folds back at the faces
  // (kTransform, engine/search/box_transform.h): points on a face are judged
  // as they are, with no penalty.
  enum class Bounds { kPenalty, kTransform };
  Bounds bounds = Bounds::kPenalty;
  // The restart schedule: IPOP (the population grows by population_growth
  // each restart) or BIPOP (Hansen 2009: large restarts as IPOP's,
  // interleaved with small-population, small-step ones that spend as many
  // evaluations in all; kBipopBest starts the small ones at the best feasible
  // point so far instead of a guess or a uniform mean).
  // kRefine: every restart after the first starts from the best feasible
  // point so far with step refine_sigma and population popsize (before a
  // feasible point exists, as kIpop).
  enum class Restarts { kIpop, kBipop, kBipopBest, kRefine };
  Restarts restarts = Restarts::kIpop;
  // A restart ends when its best fitness has gained at most stagnation_m (m)
  // over the last stagnation_generations generations (0: never), so that the
  // budget goes to the restarts after it.
  double stagnation_m = 0;
  int stagnation_generations = 100;
  // CMA-ES's own stop on a flat best fitness (cmaes.h, tol_fun) looks back
  // this many generations (0: Hansen's 10 + ceil(30 n / lambda), 29 at
  // lambda 24 and 11 at lambda 768, where a rugged landscape's best stalls
  // that long on the way up; the broad jump's default: run_spec.cpp).
  int tol_fun_generations = 0;
  // When the global stage's best point fails the final judge: this many
  // evaluations of CMA-ES from it ranked by the final judge
  // (engine/pipeline/rescue.h); 0: none.
  int rescue = 360;
  // The scouts (0: none): before the restarts above, `scouts` CMA-ES
  // descents judged at h alone (a quarter of the work of the search's
  // ladder), each of population popsize and step scout_sigma from a
  // squat-first mean (the countermovement guess's deep squat in the first
  // half of each joint's free points, the rest uniform as a uniform
  // restart's), raced by successive halving: each runs scout_rung
  // evaluations, the better half goes on to 2 scout_rung, the better half
  // of those to 4 scout_rung, ..., the last one until it stops (its own
  // criteria, or a gain of at most kScoutStagnation_m over
  // stagnation_generations generations), until scout x evaluations
  // evaluations at h are spent. scout_rung 0: that budget / (2.5 scouts),
  // at least one generation, so that the race spends it by its fourth rung
  // (24 scouts: 24 to the rung, 12 to twice it, 6 to 4x, 3 to 8x). Restart 0
  // then starts from the scouts' best point with step refine_sigma, on the
  // search's ladder.
  double scout = 9;
  int scouts = 24;
  int scout_rung = 0;
  // Independent rounds of the global stage: each round is the scouts' race
  // (its own seed) and the restarts after it, with search.evaluations of its
  // own; the run's global best is the best over the rounds. One round ends
  // within 1 % of best known in about 4 of 9 vertical runs, so four miss in
  // about 1 of 10 (measured: 4 of 40; reports/search-quality.md). (The broad
  // jump keeps 1 unless given: run_spec.cpp.)
  int rounds = 4;
  double scout_sigma = 0.3;    // rad
  double refine_sigma = 0.02;  // rad
};

inline constexpr double kScoutStagnation_m = 1e-4;
// A broad jump's defaults (run_spec.cpp): no scouts, and unless
// search.evaluations or search.popsize is given, two descents (restarts of
// one population: population_growth 1) of this population, this many
// evaluations each, whose CMA-ES stop looks back this many generations.
// Its landscape is rugged at population 24 and smooth enough at 384-768;
// a descent of 100000 evaluations at 384 is 260 generations, and on the way
// up its best stalls for more than the 11-12 generations of Hansen's window
// there. Two
// descents of 384 ended in the forward jump's upper sub-basin (0.59-0.61 m)
// in 7 of 10 runs on Table VIII's cells, where one of 768 with the same
// budget did in 2 of 10 (reports/search-quality.md, "The broad jump: two
// descents of 384").
inline constexpr int kBroadEvaluations = 200000;
inline constexpr int kBroadPopsize = 384;
inline constexpr int kBroadRestartEvaluations = 100000;
inline constexpr int kBroadTolFunGenerations = 50;

}  // namespace jumpsweep
