#include "engine/pipeline/search_score.h"

#include <algorithm>
#include <cmath>

#include "engine/search/initial_guess.h"

namespace jumpsweep {

std::vector<int> SearchLadder(const RunSpec& spec) {
  switch (spec.search.ladder) {
    case SearchSettings::Ladder::kH: return {1};
    case SearchSettings::Ladder::kHAndFinest: return {1, FullLadder().back()};
    case SearchSettings::Ladder::kFull: break;
  }
  return FullLadder();
}

namespace {

// search.ladder_cutoff as the judges' stop_above (0: never stop early).
double LadderCutoff(const RunSpec& spec) {
  return spec.search.ladder_cutoff > 0 ? spec.search.ladder_cutoff : INFINITY;
}

}  // namespace

ScoreContext::ScoreContext(const RunSpec& spec)
    : ScoreContext(spec, Judge(spec, SearchLadder(spec), LadderCutoff(spec), SearchMargins(spec))) {}

ScoreContext::ScoreContext(const RunSpec& spec, const std::vector<int>& divisors)
    : ScoreContext(spec, Judge(spec, divisors)) {}

ScoreContext::ScoreContext(const RunSpec& spec, Judge j)
    : judge(std::move(j)),
      penalty(spec.search.penalty),
      design(judge.design()),
      num_motion(3 * spec.sim.layout.num_free) {
  if (spec.search.verify > 0) final_judge = std::make_shared<const Judge>(spec, FinalLadder());
  if (spec.search.scout > 0 || LazyLadder(spec)) {
    h_judge = std::make_shared<const Judge>(spec, std::vector<int>{1}, LadderCutoff(spec),
                                            SearchMargins(spec));
  }
  const int F = spec.sim.layout.num_free;
  for (int i = 0; i < num_motion; ++i) {
    box.lower.push_back(kJointLower[i / F]);
    box.upper.push_back(kJointUpper[i / F]);
  }
  for (size_t d = 0; d < design.size(); ++d) {
    box.lower.push_back(0.0);
    box.upper.push_back(kDesignSpan);
  }
}

SplitPoint Split(const ScoreContext& c, const std::vector<double>& x) {
  const std::vector<double> clamped = search::Clamp(c.box, x);
  SplitPoint p;
  p.motion.assign(clamped.begin(), clamped.begin() + c.num_motion);
  for (size_t d = 0; d < c.design.size(); ++d) {
    p.design.push_back(FromSearchUnits(c.design[d], clamped[c.num_motion + d]));
  }
  return p;
}

namespace {

// The verdict of `judge` on clamp(x), and x's distance outside the box.
struct Judged {
  MotionVerdict verdict;
  double box = 0;  // sum_i |x_i - clamp(x_i)|
};
Judged JudgeWith(const ScoreContext& c, const Judge& judge, const std::vector<double>& x,
                 const LadderJudgement* nominal_at_h = nullptr) {
  // Reused per thread: this is the search's inner loop.
  thread_local std::vector<double> clamped;
  thread_local std::vector<double> design;
  clamped.assign(x.begin(), x.end());
  double box = 0;  // sum_i |x_i - clamp(x_i)|
  for (size_t i = 0; i < x.size(); ++i) {
    clamped[i] = std::clamp(x[i], c.box.lower[i], c.box.upper[i]);
    box += std::abs(x[i] - clamped[i]);
  }
  design.resize(c.design.size());
  for (size_t d = 0; d < design.size(); ++d) {
    design[d] = FromSearchUnits(c.design[d], clamped[c.num_motion + d]);
  }
  return {judge(clamped.data(), design, /*describe=*/false, nominal_at_h), box};
}

search::MotionScore Rank(const ScoreContext& c, const Judged& j) {
  return search::RankMotion(j.verdict.feasible, j.verdict.performance, j.verdict.violation, j.box,
                            c.penalty);
}

search::MotionScore ScoreWith(const ScoreContext& c, const Judge& judge, const std::vector<double>& x) {
  return Rank(c, JudgeWith(c, judge, x));
}

}  // namespace

search::MotionScore ScoreMotion(const ScoreContext& c, const std::vector<double>& x) {
  return ScoreWith(c, c.judge, x);
}

search::MotionScore VerifyMotion(const ScoreContext& c, const std::vector<double>& x) {
  return ScoreWith(c, *c.final_judge, x);
}

search::MotionScore ScoreAtH(const ScoreContext& c, const std::vector<double>& x) {
  return ScoreWith(c, *c.h_judge, x);
}

bool LazyLadder(const RunSpec& spec) { return SearchLadder(spec).size() > 1 && spec.search.verify == 0; }

search::Fitness::Bounded BoundMotion(const ScoreContext& c, const std::vector<double>& x) {
  auto at_h = std::make_shared<const Judged>(JudgeWith(c, *c.h_judge, x));
  return {Rank(c, *at_h), [&c, x, at_h] { return Rank(c, JudgeWith(c, c.judge, x, &at_h->verdict.nominal)); }};
}

search::GlobalSearchResult GlobalSearchOf(const RunSpec& spec, const ScoreContext& context,
                                          uint64_t seed, const search::BatchRunner& for_each) {
  search::SearchProblem problem{spec.sim.layout, spec.sim.q_start, spec.sim.q_final, spec.Model(),
                                context.box, {}};
  const std::vector<double> nominal = NominalDesign(spec);
  for (size_t d = 0; d < nominal.size(); ++d) {
    problem.design_start.push_back(ToSearchUnits(context.design[d], nominal[d]));
  }
  search::Fitness fitness{[&](const std::vector<double>& x) { return ScoreMotion(context, x); },
                          [&](const std::vector<double>& x) { return VerifyMotion(context, x); },
                          {},
                          {}};
  if (spec.search.scout > 0) fitness.scout = [&](const std::vector<double>& x) { return ScoreAtH(context, x); };
  if (context.lazy_ladder && LazyLadder(spec)) {
    fitness.bound = [&](const std::vector<double>& x) { return BoundMotion(context, x); };
  }
  return search::GlobalSearch(spec.search, problem, fitness, seed, for_each);
}

}  // namespace jumpsweep
