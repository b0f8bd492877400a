#include "engine/sim/step_ladder.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/sim/simulate_double.h"

namespace jumpsweep {
namespace {

// Relative drift below this J_perf is measured against it instead, m (a
// motion that does not jump has no meaningful relative drift).
constexpr double kDriftFloor_m = 0.001;

}  // namespace

StepLadder::StepLadder(const SimSettings& sim, std::vector<int> divisors)
    : divisors_(std::move(divisors)) {
  if (divisors_.empty() || divisors_[0] != 1) {
    throw std::invalid_argument("a step ladder starts with the divisor 1");
  }
  for (int d : divisors_) {
    SimSettings s = sim;
    s.dt_s = sim.dt_s / d;  // t_f / (h / d) = d N: still an integer
    sims_.push_back(s);
    splines_.emplace_back(s.layout, s.t_final_s, s.NumSteps());
  }
}

std::string StepName(int divisor) { return divisor == 1 ? "h" : "h/" + std::to_string(divisor); }

LadderJudgement JudgeOnLadder(const RobotModel& model, const StepLadder& ladder,
                              const FeasibilityLimits& limits, const double* free, bool describe,
                              Trajectory<double>* tr_out, double stop_above,
                              const LadderJudgement* at_h) {
  if (at_h && (at_h->steps.size() != 1 || at_h->dt_s[0] != ladder.sim(0).dt_s || tr_out)) {
    throw std::invalid_argument("JudgeOnLadder: at_h is a one-step judgement at the ladder's h, "
                                "and then there is no trajectory at h to keep");
  }
  // Reused per thread: the search calls this in its inner loop.
  thread_local Trajectory<double> scratch;
  LadderJudgement j;
  j.feasible = true;
  j.divisors = ladder.divisors();
  for (int i = 0; i < ladder.size(); ++i) j.dt_s.push_back(ladder.sim(i).dt_s);
  for (int i = 0; i < ladder.size(); ++i) {
    bool ok = true;     // the simulation reached t_f
    std::string error;  // else why not
    if (i == 0 && at_h) {  // judged already: the same summary the simulation here would give
      j.steps.push_back(at_h->steps[0]);
      ok = at_h->simulated_at_h;
      error = at_h->error;  // a one-step judgement's error has no "at h: "
      j.lcp_fallbacks = at_h->lcp_fallbacks;
    } else {
      Trajectory<double>& tr = (i == 0 && tr_out) ? *tr_out : scratch;
      Simulate<double>(model, ladder.sim(i), ladder.splines(i), free, &tr);
      j.steps.push_back(Summarize(limits, model, tr, describe));
      ok = tr.ok;
      error = tr.error;
      if (i == 0) j.lcp_fallbacks = tr.lcp_fallbacks;
    }
    const MotionSummary& s = j.steps.back();
    if (i == 0) j.simulated_at_h = ok;
    if (!ok && j.simulated) {
      j.simulated = false;
      j.error = (ladder.size() > 1 ? "at " + StepName(ladder.divisor(i)) + ": " : "") + error;
    }
    j.feasible = j.feasible && s.feasibility.feasible;
    j.violation += s.feasibility.violation;
    if (describe) {
      const std::string at = ladder.size() > 1 ? "at " + StepName(ladder.divisor(i)) + ": " : "";
      for (const std::string& v : s.feasibility.violations) j.violations.push_back(at + v);
    }
    if (j.violation > stop_above && i + 1 < ladder.size()) {
      j.complete = false;
      j.violation *= static_cast<double>(ladder.size()) / (i + 1);
      j.performance = j.steps[0].performance;
      return j;
    }
  }
  j.performance = j.steps[0].performance;
  // The spread of J over the ladder: it bounds |J(h/a) - J(h/b)| for every
  // pair of steps, so every replay at a step of the ladder, judged on a
  // sub-ladder of its own, sees a smaller drift.
  const double scale = std::max(std::abs(j.performance), kDriftFloor_m);
  double lo = j.performance, hi = j.performance, farthest = 0;
  for (int i = 1; i < ladder.size(); ++i) {
    const double p = j.steps[i].performance;
    lo = std::min(lo, p), hi = std::max(hi, p);
    if (std::abs(p - j.performance) > farthest) {
      farthest = std::abs(p - j.performance);
      j.drift_divisor = ladder.divisor(i);
    }
  }
  j.drift = (hi - lo) / scale;
  if (j.drift > limits.step_drift) {
    j.feasible = false;
    j.violation += j.drift / limits.step_drift - 1;
    if (describe) {
      std::ostringstream os;
      os << "J_perf moves by " << j.drift * 100 << " % over the steps h.."
         << StepName(ladder.divisor(ladder.size() - 1)) << " (" << j.steps[0].performance
         << " m at h, farthest at " << StepName(j.drift_divisor) << "), more than "
         << limits.step_drift * 100 << " %";
      j.violations.push_back(os.str());
    }
  }
  return j;
}

}  // namespace jumpsweep
