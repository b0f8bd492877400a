// The global stage of a run's search: IPOP-CMA-ES (Auger & Hansen, "A
// restart CMA evolution strategy with increasing population size", CEC
// 2005) over the 3 x num_free free control points, on the double
// simulation, ranked by MotionScore (feasibility first, then J_perf). The
// search knows its settings, the problem's shape (SearchProblem) and a
// fitness callback; what a point is worth is the caller's (the run's judge,
// engine/pipeline/search_score.h).
//
// Restart r runs CMA-ES with population lambda_0 2^r from mean m_r and step
// sigma0 until a termination criterion of Cmaes holds or the evaluation
// budget is spent. m_0, m_1, m_2 are the hold-extend, sequenced and linear
// guesses (MODEL.md §5); later means are uniform in the box spanned by
// q_start and q_final, widened by sigma0 on each side and clipped to the
// joint limits. Every random number comes from `seed` (derived from the
// run's content) and the restart index.
//
// The scouts (search.scout > 0, the default; SearchSettings): first,
// search.scouts CMA-ES descents of population lambda_0 and step scout_sigma
// judged at h alone (a quarter of the work of h and h/8), each from a
// squat-first mean (the countermovement guess's squat in the first half of
// each joint's free points, the rest uniform as a uniform restart's), raced
// by successive halving (each to scout_rung evaluations, the better half to
// twice that, ..., the last until it stops), until search.scout x
// search.evaluations evaluations at h are spent; restart 0 then starts from
// the best of them with step refine_sigma, and the restarts follow as
// above, one later each.
//
// Off by default (SearchSettings): a stagnation stop that ends a restart
// early; BIPOP's schedule (large restarts as above, interleaved with small
// ones of population lambda_0 (lambda_L / 2 lambda_0)^(U^2) and step
// sigma0 10^(-2U)); and CMA-ES over all of R^n with each point folded into
// the box (box_transform.h) instead of clamped and ranked with its distance.
//
// Each generation's candidates are evaluated through `for_each` (e.g. in
// parallel), each into its own slot, and told in order: the result is the
// same for any number of threads.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/model/robot_model.h"
#include "engine/search/motion_score.h"
#include "engine/search/search_stop.h"
#include "engine/spec/search_settings.h"
#include "engine/spline/joint_splines.h"

namespace jumpsweep::search {

// for_each(n, fn) calls fn(0..n-1), in any order and on any threads.
using BatchRunner = std::function<void(int, const std::function<void(int)>&)>;

struct Candidate {
  std::vector<double> x;  // clamped free control points, rad
  MotionScore score;
};

inline constexpr int kHistory = 8;

struct RestartRecord {
  int round = 0;  // search.rounds: the round it ran in
  int restart = 0;  // its index in its round
  int lambda = 0;
  int generations = 0;
  int64_t evaluations = 0;
  std::string start;  // where the mean started: hold-extend, sequenced, linear, uniform
  SearchStop stop = SearchStop::kNone;  // Cmaes::stop(), or the search's budgets
  // Under BIPOP, the restart's regime and its first step (rad); under IPOP
  // kNone and sigma0.
  // kScout: a scout, ranked at h alone (its best is not comparable with
  // the other restarts' and is never the search's best).
  enum class Regime { kNone, kLarge, kSmall, kScout };
  Regime regime = Regime::kNone;
  double sigma = 0;
  Candidate best;     // best candidate of this restart
  // The restart's earlier bests that were feasible at the search's ladder,
  // oldest first, the last kHistory of them: the final judge's fallbacks
  // when `best` fails at a step the search does not see.
  std::vector<Candidate> history;
  // search.verify: candidates judged by the final judge, and how many of
  // them it rejected.
  int verified = 0;
  int rejected = 0;
  double wall_time_s = 0;
};

// The round in a row's label: "round 2, " for a record of round 2 (as in
// "cmaes restart 0 (round 2, lambda 24, from scouts)"), "" for round 0.
inline std::string RoundLabel(const RestartRecord& r) {
  return r.round > 0 ? "round " + std::to_string(r.round) + ", " : "";
}

// The best feasible performance found so far, each time it improves.
struct ProgressPoint {
  int64_t evaluations = 0;
  double wall_time_s = 0;   // since the search began
  double performance = 0;   // J_perf of the best feasible candidate, m
};

struct GlobalSearchResult {
  std::vector<RestartRecord> restarts;  // per round, its scouts first
  int64_t evaluations = 0;         // on the search's ladder
  int64_t scout_evaluations = 0;  // the scouts', at h
  Candidate best;  // best over all restarts
  std::vector<ProgressPoint> progress;
};

// What is searched: x = [3 x num_free control points (rad, joint-major),
// then any design coordinates (normalized units)].
struct SearchProblem {
  SplineLayout layout;                  // the free control points' layout
  std::array<double, 3> q_start{}, q_final{};  // the task's postures, rad
  RobotModel model;                     // the countermovement guess's
  SearchBox box;                        // every coordinate's bounds
  std::vector<double> design_start;     // the guess restarts' design coordinates
};

// The fitness of a point (thread-safe); `verify`, the final judge's, for
// settings.verify > 0.
struct Fitness {
  std::function<MotionScore(const std::vector<double>&)> score;
  std::function<MotionScore(const std::vector<double>&)> verify;
  std::function<MotionScore(const std::vector<double>&)> scout;  // at h alone, for settings.scout > 0
  // The lazy ladder (empty: off): a point judged at h alone, whose
  // LadderBound is at most score's fitness, and how to go on from there to
  // score's own judgement (the same, bit for bit, without simulating h
  // again). A restart then judges on the ladder only the candidates whose
  // finer steps can change what it keeps (global_search.cpp): the search's
  // result is the same as without it.
  struct Bounded {
    MotionScore at_h;
    std::function<MotionScore()> ladder;
  };
  std::function<Bounded(const std::vector<double>&)> bound;
};

// The lower bound of the ladder's fitness that a judgement at h alone gives:
// the ladder's J_perf is J_perf at h and its violation is h's plus the finer
// steps' (never less), so its fitness (motion_score.h) is at least h's, or
// at least kInfeasibleOffset where the ladder's violation reaches that.
inline double LadderBound(const MotionScore& at_h) { return std::min(at_h.fitness, kInfeasibleOffset); }

GlobalSearchResult GlobalSearch(const SearchSettings& settings, const SearchProblem& problem,
                                const Fitness& fitness, uint64_t seed,
                                const BatchRunner& for_each = {});

// Up to `count` restart bests (not the scouts') in rank order, each at least `min_distance`
// (rad, max norm) from those before it: the candidates worth polishing.
std::vector<const RestartRecord*> DistinctBest(const GlobalSearchResult& result, int count,
                                               double min_distance = 0.05);

}  // namespace jumpsweep::search
