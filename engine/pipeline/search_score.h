// The run's fitness for the global search (engine/search/): its Judge on
// the search's step ladder (search.ladder; every row is judged again by the
// final judge on h, h/2, ..., h/64), with the search's cutoff and margins,
// ranked by search::RankMotion (feasibility first, then J_perf). A robust
// run ranks by its worst case (J_perf the least over the nominal model and
// the scenarios, the violation their sum), a co-design run each point at
// its own design: the Judge decides.
//
// Co-design (engine/spec/design.h): a search point is x = [3 x num_free
// control points (rad), then one coordinate per design value in normalized
// units [0, kDesignSpan]]; Split turns it into the motion and the design
// values judged.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/pipeline/judge.h"
#include "engine/search/global_search.h"
#include "engine/search/motion_score.h"
#include "engine/spec/run_spec.h"

namespace jumpsweep {

// The divisors of the search's step ladder (search.ladder).
std::vector<int> SearchLadder(const RunSpec& spec);

// What a score needs, built once per run and shared read-only.
struct ScoreContext {
  // The search's judge: its ladder (SearchLadder), its cutoff and margins.
  explicit ScoreContext(const RunSpec& spec);
  // The exact judge on `divisors` (no cutoff, no margins): cross-seeded
  // replays, the search-quality benchmark.
  ScoreContext(const RunSpec& spec, const std::vector<int>& divisors);
  Judge judge;
  // The final judge (FinalLadder, no margins) for search.verify > 0.
  std::shared_ptr<const Judge> final_judge;
  // The search's cutoff and margins at h alone (search.scout > 0 or
  // LazyLadder): the scouts' judge and the lazy ladder's first step.
  std::shared_ptr<const Judge> h_judge;
  // The lazy ladder (Fitness::bound) on, where LazyLadder allows it; off
  // only to compare (the search's result is the same either way).
  bool lazy_ladder = true;
  double penalty = 0;                    // search.penalty
  // Per coordinate: the joint limits on the free points (rad), then
  // [0, kDesignSpan] for each design coordinate.
  search::SearchBox box;
  std::vector<DesignCoordinate> design;  // the judge's design coordinates
  int num_motion = 0;                    // 3 x num_free

 private:
  ScoreContext(const RunSpec& spec, Judge judge);
};

// A search point split into its motion (clamped control points, rad) and
// its design values (in the keys' units; none for a run without design).
struct SplitPoint {
  std::vector<double> motion;
  std::vector<double> design;
};
SplitPoint Split(const ScoreContext& context, const std::vector<double>& x);

// Judges clamp(x) (double precision) and ranks it. Thread-safe.
search::MotionScore ScoreMotion(const ScoreContext& context, const std::vector<double>& x);

// The same rank by the final judge (search.verify); context.final_judge set.
search::MotionScore VerifyMotion(const ScoreContext& context, const std::vector<double>& x);

// The same rank at h alone (the scouts'); context.h_judge set.
search::MotionScore ScoreAtH(const ScoreContext& context, const std::vector<double>& x);

// Whether the search's judge has steps beyond h for the lazy ladder to
// skip: a ladder of more than h, and no search.verify (which judges every
// candidate by the final judge).
bool LazyLadder(const RunSpec& spec);

// The lazy ladder's bound: ScoreAtH, and how to go on to ScoreMotion from
// it (its first step not simulated again; the same score, bit for bit).
search::Fitness::Bounded BoundMotion(const ScoreContext& context, const std::vector<double>& x);

// The global stage of the run: search::GlobalSearch over spec.search, the
// spec's layout, postures and joint limits, ranked by ScoreMotion (and
// VerifyMotion), the design coordinates' restarts from the nominal design.
search::GlobalSearchResult GlobalSearchOf(const RunSpec& spec, const ScoreContext& context,
                                          uint64_t seed, const search::BatchRunner& for_each = {});

}  // namespace jumpsweep
