#include "engine/opt/ridge_walk.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>

#include "engine/motor/motor.h"
#include "engine/opt/linear_program.h"
#include "engine/sim/simulate_jet.h"
#include "engine/spline/speed_peaks.h"

namespace jumpsweep {
namespace {

// The rows whose limit may be zero are normalized as the graded violation
// is: kClearanceScale_m, kTouchdownScale_mps (summary.h).
// Cost of the LP's slack per normalized unit, m. It only keeps the LP
// feasible where the linearization is inconsistent.
constexpr double kSlackCost = 1e3;

enum Rule : int64_t {
  kTorqueUp, kTorqueDown, kSpeedUp, kSpeedDown, kPenetration, kClearance, kApproach, kZone,
  kLastStep, kTrunkUp, kTrunkDown, kHeight, kDriftUp, kDriftDown
};
// Key = ((rule x 16 + ladder step) x 10^6 + time step or slot) x 256 + index.
int64_t Key(Rule rule, int step, int k, int i) {
  return ((static_cast<int64_t>(rule) * 16 + step) * 1000000 + k) * 256 + i;
}

// Adds the row `r` <= 0 unless it is more than `window` inside its limit.
void AddRow(int64_t key, const Jet& r, int n, double window, RuleRows* rows, bool always = false) {
  if (!always && r.a < -window) return;
  rows->g.push_back(r.a);
  rows->a.push_back(r.v.head(n));
  rows->key.push_back(key);
}

}  // namespace

RuleRows LinearizeRules(const RobotModel& model, const StepLadder& ladder,
                        const FeasibilityLimits& lim, const std::vector<double>& x, double window) {
  const int n = static_cast<int>(x.size());
  RuleRows rows;
  if (n > kJetStride) {
    rows.simulated = false;  // one Jet pass carries kJetStride derivatives
    return rows;
  }
  std::vector<Jet> xj(n);
  for (int i = 0; i < n; ++i) xj[i] = Jet(x[i], i);
  const Motors judged = lim.motors.Scaled(lim.limit_slack);
  const double vel = lim.limit_slack * lim.velocity_radps;
  const double z_stand = StandingComHeight(model);
  const double trunk = lim.trunk_angle_deg * 3.14159265358979323846 / 180.0;
  std::vector<Jet> perf(ladder.size());
  Trajectory<Jet> tr;
  for (int s = 0; s < ladder.size(); ++s) {
    Simulate<Jet>(model, ladder.sim(s), ladder.splines(s), xj.data(), &tr);
    if (!tr.ok) {
      rows.simulated = false;
      return rows;
    }
    const int N = tr.num_steps;
    for (int k = 0; k < N; ++k) {
      for (int j = 0; j < 3; ++j) {
        const Jet omega = (tr.v[k](3 + j) + tr.v[k + 1](3 + j)) * 0.5;
        const TorqueBounds<Jet> b = TorqueRange(judged, j, omega);
        const double ts = judged.torque_Nm[j];
        AddRow(Key(kTorqueUp, s, k, j), (tr.tau[k](j) - b.upper) / ts, n, window, &rows);
        AddRow(Key(kTorqueDown, s, k, j), (b.lower - tr.tau[k](j)) / ts, n, window, &rows);
      }
    }
    if (s == 0) {  // the spline is the same on every step
      const JointSplines& sp = ladder.splines(0);
      const SimSettings& sim = ladder.sim(0);
      for (int j = 0; j < 3; ++j) {
        const std::vector<Jet> ctrl = sp.ControlPoints(j, sim.q_start, xj.data(), sim.q_final);
        std::vector<double> ctrl_d(ctrl.size());
        for (size_t i = 0; i < ctrl.size(); ++i) ctrl_d[i] = ctrl[i].a;
        const std::vector<double> times = SpeedCriticalTimes(sp.basis(), ctrl_d.data());
        for (int slot = 0; slot < static_cast<int>(times.size()); ++slot) {
          // At an interior extremum dt/dP does not enter: the Jet is exact.
          const Jet qd = sp.basis().Value(ctrl, times[slot], 1);
          AddRow(Key(kSpeedUp, s, slot, j), (qd - vel) / vel, n, window, &rows);
          AddRow(Key(kSpeedDown, s, slot, j), (-qd - vel) / vel, n, window, &rows);
        }
      }
    }
    for (int k = 0; k <= N; ++k) {
      for (int p = 0; p < 2; ++p) {
        AddRow(Key(kPenetration, s, k, p), (-tr.gap[k](p) - lim.penetration_m) / lim.penetration_m, n,
               window, &rows);
      }
      const std::array<Jet, 4> z = BodyPointHeights(model, tr.q[k]);  // ankle, knee, hip, trunk top
      for (int i = 0; i < 4; ++i) {
        AddRow(Key(kClearance, s, k, i), (lim.body_clearance_m - z[i]) / kClearanceScale_m, n, window,
               &rows);
      }
    }
    for (int p = 0; p < 2; ++p) {
      for (int k = 1; k < N; ++k) {
        const bool free = tr.impulse[k](2 * p) == 0.0;
        const bool approach = free && tr.gap[k](p).a < lim.touchdown_zone_m;
        const bool touchdown = !free && tr.impulse[k - 1](2 * p) == 0.0;
        const bool departure = free && tr.impulse[k - 1](2 * p) != 0.0;  // counts as 0 (summary.cpp)
        if (departure) continue;
        if (approach || touchdown) {
          AddRow(Key(kApproach, s, k, p), (-tr.contact_vel[k](p) - lim.touchdown_speed_mps) / kTouchdownScale_mps,
                 n, window, &rows, /*always=*/true);
        } else if (free) {
          AddRow(Key(kZone, s, k, p), (lim.touchdown_zone_m - tr.gap[k](p)) / kClearanceScale_m, n, window,
                 &rows);
        }
      }
      if (tr.impulse[N - 1](2 * p) == 0.0) {
        AddRow(Key(kLastStep, s, N, p), -(tr.gap[N - 1](p) + tr.contact_vel[N](p) * tr.dt_s) / kClearanceScale_m,
               n, window, &rows);
      }
    }
    AddRow(Key(kTrunkUp, s, 0, 0), (tr.trunk_angle[N] - trunk) / trunk, n, window, &rows);
    AddRow(Key(kTrunkDown, s, 0, 0), (-tr.trunk_angle[N] - trunk) / trunk, n, window, &rows);
    const double min_z = lim.broad_min_height_ratio * z_stand;
    if (lim.broad) AddRow(Key(kHeight, s, 0, 0), (min_z - tr.com[N](1)) / min_z, n, window, &rows);
    perf[s] = lim.broad ? tr.com[N](0) - tr.com[0](0) : tr.com[N](1) - z_stand;
  }
  // The spread over max(|J(h)|, 1 mm) (step_ladder.h), the scale's own
  // derivative included.
  const Jet scale = std::abs(perf[0].a) > 1e-3 ? abs(perf[0]) : Jet(1e-3);
  for (int s = 1; s < ladder.size(); ++s) {
    AddRow(Key(kDriftUp, s, 0, 0), (perf[s] - perf[0]) / scale - lim.step_drift, n, window, &rows);
    AddRow(Key(kDriftDown, s, 0, 0), (perf[0] - perf[s]) / scale - lim.step_drift, n, window, &rows);
  }
  rows.value = perf[0].a;
  rows.grad = perf[0].v.head(n);
  return rows;
}

std::string RuleRowName(int64_t key, const StepLadder& ladder) {
  const int i = static_cast<int>(key % 256);
  key /= 256;
  const int k = static_cast<int>(key % 1000000);
  key /= 1000000;
  const int s = static_cast<int>(key % 16);
  const auto rule = static_cast<Rule>(key / 16);
  static const char* joints[] = {"hip", "knee", "ankle"};
  static const char* points[] = {"heel", "toe"};
  static const char* body[] = {"ankle", "knee", "hip", "trunk top"};
  const double h = ladder.sim(s).dt_s;
  std::ostringstream o;
  const auto at = [&](int step) { o << " at " << StepName(ladder.divisor(s)) << ", t = " << step * h << " s"; };
  switch (rule) {
    case kTorqueUp: o << joints[i] << " torque (upper)"; at(k); break;
    case kTorqueDown: o << joints[i] << " torque (lower)"; at(k); break;
    case kSpeedUp: o << joints[i] << " speed (+), critical time " << k; break;
    case kSpeedDown: o << joints[i] << " speed (-), critical time " << k; break;
    case kPenetration: o << points[i] << " penetration"; at(k); break;
    case kClearance: o << body[i] << " clearance"; at(k); break;
    case kApproach: o << points[i] << " approach speed"; at(k); break;
    case kZone: o << points[i] << " out of the touchdown zone"; at(k); break;
    case kLastStep: o << points[i] << " free over the last step at " << StepName(ladder.divisor(s)); break;
    case kTrunkUp: case kTrunkDown: o << "trunk angle at t_f at " << StepName(ladder.divisor(s)); break;
    case kHeight: o << "COM height at t_f at " << StepName(ladder.divisor(s)); break;
    case kDriftUp: case kDriftDown: o << "drift to " << StepName(ladder.divisor(s)); break;
  }
  return o.str();
}

RidgeWalkResult WalkRidge(const RobotModel& model, const StepLadder& ladder,
                          const FeasibilityLimits& limits, const std::vector<double>& lower,
                          const std::vector<double>& upper, std::vector<double> x0, double value0,
                          const RidgeJudge& judge, const RidgeWalkOptions& options) {
  const int n = static_cast<int>(x0.size());
  RidgeWalkResult r;
  r.x = std::move(x0);
  r.value = value0;
  double delta = options.initial_step;
  std::map<int64_t, double> curvature;  // c_i per row key, per rad^2
  RuleRows rows;
  bool stale = true;  // rows are not at r.x
  const auto finish = [&](std::string why) {
    r.stop = std::move(why);
    if (stale) rows = LinearizeRules(model, ladder, limits, r.x, options.row_window);
    for (size_t i = 0; i < rows.g.size(); ++i) {
      if (rows.g[i] > -options.binding) r.binding.push_back(RuleRowName(rows.key[i], ladder));
    }
    return r;
  };
  while (r.iterations < options.max_iterations) {
    if (delta < options.min_step) return finish("the step fell below min_step");
    if (stale) {
      rows = LinearizeRules(model, ladder, limits, r.x, options.row_window);
      ++r.iterations;
      stale = false;
      if (!rows.simulated) return finish("the Jet simulation failed");
    }
    // Columns: d (n), then the slack t >= 0.
    const int m = static_cast<int>(rows.g.size());
    LinearProgram lp;
    lp.c = Eigen::VectorXd::Zero(n + 1);
    lp.c.head(n) = rows.grad;
    lp.c(n) = -kSlackCost;
    lp.lower.resize(n + 1);
    lp.upper.resize(n + 1);
    for (int i = 0; i < n; ++i) {
      lp.lower(i) = std::max(-delta, lower[i] - r.x[i]);
      lp.upper(i) = std::min(delta, upper[i] - r.x[i]);
    }
    lp.lower(n) = 0;
    lp.upper(n) = 1e3;
    lp.A.resize(m, n + 1);
    lp.b.resize(m);
    std::map<int64_t, int> row_of;
    for (int i = 0; i < m; ++i) {
      lp.A.row(i).head(n) = rows.a[i].transpose();
      lp.A(i, n) = -1.0;
      const auto c = curvature.find(rows.key[i]);
      lp.b(i) = -rows.g[i] - (c == curvature.end() ? 0.0 : c->second * delta * delta);
      row_of[rows.key[i]] = i;
    }
    const LpSolution sol = SolveLinearProgram(lp);
    if (!sol.solved) return finish("LP: " + sol.status);
    const Eigen::VectorXd d = sol.x.head(n);
    if (rows.grad.dot(d) < options.min_gain) return finish("the predicted gain fell below min_gain");
    std::vector<double> trial(r.x);
    for (int i = 0; i < n; ++i) trial[i] = std::clamp(trial[i] + d(i), lower[i], upper[i]);
    const std::optional<double> value = judge(trial);
    ++r.judged;
    if (value && *value > r.value) {
      r.x = std::move(trial);
      r.value = *value;
      ++r.accepted;
      delta = std::min(2 * delta, options.max_step);
      stale = true;
      continue;
    }
    // The rows that broke by more than predicted get a curvature.
    const RuleRows at_trial = LinearizeRules(model, ladder, limits, trial, options.row_window);
    ++r.iterations;
    const double step = d.lpNorm<Eigen::Infinity>();
    for (size_t i = 0; at_trial.simulated && step > 0 && i < at_trial.g.size(); ++i) {
      if (at_trial.g[i] <= 0) continue;
      const auto row = row_of.find(at_trial.key[i]);
      if (row == row_of.end()) continue;
      const double error = at_trial.g[i] - (rows.g[row->second] + rows.a[row->second].dot(d));
      if (error > 0) {
        double& c = curvature[at_trial.key[i]];
        c = std::max(c, 2 * error / (step * step));
      }
    }
    delta *= 0.5;
  }
  return finish("max_iterations linearizations");
}

}  // namespace jumpsweep
