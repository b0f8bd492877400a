// The judge of a run's points (MODEL.md §7), built once per run from its
// spec. Every judgement of a run goes through one: the search's score
// (search_score.h, on the search's ladder with its margins), the final judge
// of every row (h, h/2, ..., h/64, no margins), the fallbacks' screen, the
// replays of stored and cross-seeded motions, and the winner's ladder.
//
// A point is a motion (3 x num_free clamped control points, rad) and a
// design (one value per design coordinate, in the keys' units; empty for a
// run without design keys). The spec decides, once, what judging means:
//   plain     the run's model on the ladder;
//   robust    spec.robust: the run's model and each named scenario on the
//             ladder: J_perf the least of them, feasible only if feasible in
//             each, the violation their sum (MotionJudge);
//   designed  spec.design (co-design): each judgement simulates the motion
//             on the model of DesignedSpec(spec, design), the design's own
//             spring, masses and leg (a co-design run has no scenarios).
#pragma once

#include <cmath>
#include <vector>

#include "engine/spec/design.h"
#include "engine/spec/motion_judge.h"
#include "engine/spec/run_spec.h"

namespace jumpsweep {

class Judge {
 public:
  // The spec's judge on the ladder of `divisors`; `stop_above` and
  // `margins` as MotionJudge's (a search's shortcut and tightened limits).
  explicit Judge(const RunSpec& spec, std::vector<int> divisors = FinalLadder(),
                 double stop_above = INFINITY, JudgeMargins margins = {});

  // Judges the motion `points` at `design` (design().size() values);
  // `nominal_at_h` as MotionJudge::Judge's.
  MotionVerdict operator()(const double* points, const std::vector<double>& design,
                           bool describe = true, const LadderJudgement* nominal_at_h = nullptr) const;
  MotionVerdict operator()(const std::vector<double>& points, const std::vector<double>& design,
                           bool describe = true) const {
    return (*this)(points.data(), design, describe);
  }

  // The run's design coordinates, in order (empty: a run without design keys).
  const std::vector<DesignCoordinate>& design() const { return design_; }

 private:
  MotionJudge judge_;                    // the nominal model (and the scenarios) on the ladder
  RunSpec spec_;                         // designed: the spec each design is applied to
  std::vector<DesignCoordinate> design_;
};

}  // namespace jumpsweep
