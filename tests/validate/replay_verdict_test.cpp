// The verdict on a torque-limited MuJoCo replay (engine/validate/replay_verdict.*):
// real replays of motions built here, judged against jumpsweep's own value
// of the same motion.
#include <doctest/doctest.h>

#include <algorithm>

#include "engine/search/initial_guess.h"
#include "engine/sim/simulate_double.h"
#include "engine/sim/summary.h"
#include "engine/spec/run_motion.h"
#include "engine/validate/replay_verdict.h"

using namespace jumpsweep;
using namespace jumpsweep::validate;

namespace {

MujocoSettings Limited() {
  MujocoSettings m;
  m.torque_limited = true;
  return m;
}

bool Names(const Verdict& v, const std::string& what) {
  return std::any_of(v.reasons.begin(), v.reasons.end(),
                     [&](const std::string& r) { return r.find(what) != std::string::npos; });
}

// Standing up from the squat to upright, foot flat (q_final = (0.3, -0.3,
// 0): alpha_trunk = -(q_hip + q_knee + q_ankle) = 0), along the engine's
// linear initial guess: slow, inside every limit, never airborne.
RunSpec StandUp() {
  return ResolveRunSpec({{"robot", "conventional"}, {"q_final", {0.3, -0.3, 0.0}}});
}

}  // namespace

TEST_CASE("a motion inside the limits that ends upright and reaches its value is performed") {
  const RunSpec s = StandUp();
  const std::vector<double> free =
      MakeInitialGuess(InitialGuess::kLinear, s.sim.layout, s.sim.q_start, s.sim.q_final);
  const MotionSummary sum = Summarize(s, s.Model(), SimulateMotion(s, free));
  REQUIRE(sum.flights.empty());
  const MujocoReplay r = ReplayInMujoco(s, free, Limited());
  REQUIRE_MESSAGE(r.ok, r.error);
  MESSAGE("engine " << sum.performance << " m, MuJoCo " << r.performance_m << " m; trunk "
                    << r.final_trunk_angle_deg << " deg; tracking " << r.max_tracking_error_rad << " rad");
  const Verdict v = JudgeReplay(s, r, sum.performance);
  CHECK_MESSAGE(v.performed, v.Text());
  CHECK(v.Text() == "performed");
  // The value rule: the same replay against a value 1 cm above its own
  // (standing up, the value is the COM height at t_f relative to standing
  // straight: a few mm below 0) is short of it.
  const Verdict high = JudgeReplay(s, r, r.performance_m + 0.01);
  CHECK_FALSE(high.performed);
  CHECK(high.reasons.size() == 1);
  CHECK(Names(high, "height"));
  // The tracking rule, at a tolerance below the replay's error.
  VerdictSettings strict;
  strict.max_tracking_error_deg = 0.5 * r.max_tracking_error_rad * 180 / 3.14159265358979323846;
  const Verdict tight = JudgeReplay(s, r, sum.performance, strict);
  CHECK_FALSE(tight.performed);
  CHECK(Names(tight, "tracking error"));
  // An unlimited replay is not a verdict on the torque-limited robot.
  const MujocoReplay unl = ReplayInMujoco(s, free);
  REQUIRE(unl.ok);
  CHECK(Names(JudgeReplay(s, unl, sum.performance), "not torque-limited"));
}

TEST_CASE("a motion that ends tilted is not performed") {
  // The linear guess to the paper's q_final ends on the toes with the trunk
  // 12.3 deg from upright in jumpsweep (§7 allows 10).
  const RunSpec s = ResolveRunSpec({{"robot", "conventional"}});
  const std::vector<double> free =
      MakeInitialGuess(InitialGuess::kLinear, s.sim.layout, s.sim.q_start, s.sim.q_final);
  const MotionSummary sum = Summarize(s, s.Model(), SimulateMotion(s, free));
  const MujocoReplay r = ReplayInMujoco(s, free, Limited());
  REQUIRE_MESSAGE(r.ok, r.error);
  CHECK(std::abs(r.final_trunk_angle_deg - sum.feasibility.final_trunk_angle_deg) < 1.0);
  const Verdict v = JudgeReplay(s, r, sum.performance);
  CHECK_FALSE(v.performed);
  CHECK(v.reasons.size() == 1);
  CHECK(Names(v, "trunk at t_f"));
}

TEST_CASE("a failed replay is not performed, with MuJoCo's reason") {
  const RunSpec s = StandUp();
  const std::vector<double> free =
      MakeInitialGuess(InitialGuess::kLinear, s.sim.layout, s.sim.q_start, s.sim.q_final);
  MujocoSettings m = Limited();
  m.max_halvings = 0;  // no halving allowed: the step cannot be shown converged
  const MujocoReplay r = ReplayInMujoco(s, free, m);
  REQUIRE_FALSE(r.ok);
  CHECK(r.error.find("did not converge") != std::string::npos);
  const Verdict v = JudgeReplay(s, r, 0.1);
  CHECK_FALSE(v.performed);
  CHECK(Names(v, "the replay failed: MuJoCo's step did not converge"));
}
