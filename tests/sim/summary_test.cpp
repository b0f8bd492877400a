// The motion summary's physical-jump rules (MODEL.md §7): flights are
// counted as jumps or unweighting, the lowest body point is tracked, and
// both rules are graded violations.
#include <doctest/doctest.h>

#include <algorithm>

#include "engine/search/initial_guess.h"
#include "engine/spec/motion_judge.h"
#include "engine/spec/run_motion.h"
#include "engine/sim/summary.h"
#include "engine/spline/speed_peaks.h"

using namespace jumpsweep;

namespace {

// A real simulated trajectory (the squat held still on the ground) to plant
// flights and configurations in: every series has its proper length.
Trajectory<double> HeldSquat(RunSpec* spec) {
  *spec = ResolveRunSpec({{"robot", "conventional"}});
  spec->sim.q_final = spec->sim.q_start;
  std::vector<double> x;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < spec->sim.layout.num_free; ++i) x.push_back(spec->sim.q_start[j]);
  Trajectory<double> tr = SimulateMotion(*spec, x);
  REQUIRE(tr.ok);
  return tr;
}

// Steps [from, to) airborne, entered with COM vertical velocity vz.
void PlantFlight(Trajectory<double>* tr, int from, int to, double vz) {
  for (int k = from; k < to; ++k) tr->impulse[k].setZero();
  tr->com_vel[from](1) = vz;
}

bool Mentions(const Feasibility& f, const std::string& what) {
  for (const auto& v : f.violations) {
    if (v.find(what) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("the held squat: no flight, no jump, lowest point the ankle") {
  RunSpec spec;
  const auto tr = HeldSquat(&spec);
  const MotionSummary s = Summarize(spec, spec.Model(), tr);
  CHECK(s.flights.empty());
  CHECK(s.jumps == 0);
  CHECK(s.takeoff_time_s == -1);
  CHECK(Mentions(s.feasibility, "0 jump(s)"));
  CHECK(s.min_clearance_point == "ankle");
  CHECK(s.min_clearance_m == doctest::Approx(spec.Model().d_m));
}

TEST_CASE("two hops are two jumps, and infeasible") {
  RunSpec spec;
  auto tr = HeldSquat(&spec);
  PlantFlight(&tr, 20, 30, 0.6);   // 50 ms up
  PlantFlight(&tr, 60, 75, 0.4);   // 75 ms up
  const MotionSummary s = Summarize(spec, spec.Model(), tr);
  REQUIRE(s.flights.size() == 2);
  CHECK(s.jumps == 2);
  CHECK(s.unweightings == 0);
  CHECK(s.flights[0].takeoff_time_s == doctest::Approx(0.100));
  CHECK(s.flights[0].duration_s == doctest::Approx(0.050));
  CHECK(s.flights[1].takeoff_vz_mps == doctest::Approx(0.4));
  CHECK(s.takeoff_time_s == doctest::Approx(0.100));  // the first jump's
  CHECK_FALSE(s.feasibility.feasible);
  CHECK(Mentions(s.feasibility, "2 jump(s)"));
  // limits.jumps = -1 turns the rule off.
  RunSpec any = spec;
  any.limits.jumps = -1;
  CHECK_FALSE(Mentions(Summarize(any, any.Model(), tr).feasibility, "jump(s)"));
  // Graded: three hops violate more than two.
  PlantFlight(&tr, 85, 95, 0.3);
  const MotionSummary three = Summarize(spec, spec.Model(), tr);
  CHECK(three.jumps == 3);
  CHECK(three.feasibility.violation == doctest::Approx(s.feasibility.violation + 1));
}

TEST_CASE("an unweighting lift-off plus one jump is one jump and one unweighting") {
  RunSpec spec;
  auto tr = HeldSquat(&spec);
  PlantFlight(&tr, 5, 14, -0.15);  // 45 ms, falling: a countermovement
  PlantFlight(&tr, 40, 70, 2.5);   // the jump
  PlantFlight(&tr, 80, 82, 0.2);   // 10 ms up: too short to be a jump
  const MotionSummary s = Summarize(spec, spec.Model(), tr);
  CHECK(s.flights.size() == 3);
  CHECK(s.jumps == 1);
  CHECK(s.unweightings == 1);
  CHECK(s.takeoff_time_s == doctest::Approx(0.200));
  CHECK_FALSE(Mentions(s.feasibility, "jump(s)"));
  const nlohmann::json f = FlightsJson(s);
  CHECK(f[0]["kind"] == "unweighting");
  CHECK(f[1]["kind"] == "jump");
  CHECK(f[2]["kind"] == "hop");
  // limits.jumps = 2 asks for hopping: now one jump is too few.
  RunSpec two = spec;
  two.limits.jumps = 2;
  CHECK(Mentions(Summarize(two, two.Model(), tr).feasibility, "expected exactly 2"));
}

TEST_CASE("a knee below the ground is infeasible, with the point and the depth") {
  RunSpec spec;
  auto tr = HeldSquat(&spec);
  REQUIRE_FALSE(Mentions(Summarize(spec, spec.Model(), tr).feasibility, "below the ground"));
  // Full dorsiflexion: the calf points down and back, the knee at
  // d + c cos(-2) = 0.0935 - 0.106 m; the thigh (alpha 0.5) and the trunk
  // (upright) rise from there.
  tr.q[50](5) = 2.0;
  tr.q[50](4) = -2.5;
  tr.q[50](3) = 0.5;
  MotionSummary s = Summarize(spec, spec.Model(), tr);
  const RobotModel m = spec.Model();
  CHECK(s.min_clearance_point == "knee");
  CHECK(s.min_clearance_m == doctest::Approx(m.d_m + m.c_m * std::cos(-2.0)));
  CHECK(s.min_clearance_m < 0);
  CHECK(s.min_clearance_time_s == doctest::Approx(0.25));
  CHECK_FALSE(s.feasibility.feasible);
  CHECK(Mentions(s.feasibility, "knee at"));
  const double shallow = s.feasibility.violation;
  tr.q[50](5) = 2.5;  // deeper
  CHECK(Summarize(spec, spec.Model(), tr).feasibility.violation > shallow);
  // limits.body_clearance_m = -0.05 tolerates it.
  RunSpec lax = spec;
  lax.limits.body_clearance_m = -0.05;
  tr.q[50](5) = 2.0;
  CHECK_FALSE(Mentions(Summarize(lax, lax.Model(), tr).feasibility, "below the ground"));
}

// MODEL.md §7, impacts: a motion that lands from an unweighting flight. The
// robot flexes its knee and hip fast enough that the ground lets it fall
// (the feet leave at 0.06 s), then extends into the ground; the toe lands at
// 0.17 s at 0.9 m/s. With the torque and velocity limits out of the way,
// the earlier rules (every other rule, on every step of the ladder) accept
// it; the touchdown rule does not, and says how fast the toe came down. With
// the real torque limit, the impact's impulse over one step is the reason:
// the torques grow as 1/h.
TEST_CASE("a landing from an unweighting flight is an impact, named with its approach speed") {
  const nlohmann::json motion = {1.919, 2.8,  1.5,  -1.0, 0.0,  -2.094, -3.1, -1.5,
                                 -0.5,  -0.3, 0.873, 1.5, 0.4,  -0.8,   -1.0};
  nlohmann::json keys = {{"robot", "conventional"}, {"spline.free_points", motion},
                         {"limits.torque", 1000}, {"limits.velocity", 1000}};
  const auto judge = [](const nlohmann::json& k) {
    const RunSpec s = ResolveRunSpec(k);
    return MotionJudge(s).Judge(*s.free_points);
  };
  keys["limits.touchdown_speed"] = 10;  // no touchdown rule: the rules before it
  const MotionVerdict before = judge(keys);
  CHECK(before.feasible);
  REQUIRE(before.nominal.steps[0].flights.size() == 2);
  CHECK(before.nominal.steps[0].flights[0].unweighting);
  keys.erase("limits.touchdown_speed");  // the default: 0.1 mm/s
  const MotionVerdict now = judge(keys);
  CHECK_FALSE(now.feasible);
  const MotionSummary& at_h = now.nominal.steps[0];
  CHECK(at_h.max_touchdown_speed_mps > 0.5);
  bool named = false;
  for (const std::string& v : now.violations) {
    named = named || (v.rfind("at h: toe touches down at 0.17 s moving down at 0.9", 0) == 0 &&
                      v.find("m/s, over the limit 0.0001 m/s") != std::string::npos);
  }
  CHECK(named);
  // Graded by how far the approach speed exceeds the limit at each step, per cm/s.
  CHECK(now.violation > before.violation + (at_h.max_touchdown_speed_mps - 1e-4) / 0.01 - 1e-9);
  // Under the real torque limit the impact needs torques that grow as 1/h.
  keys.erase("limits.torque");
  const MotionVerdict limited = judge(keys);
  const auto peak = [](const MotionSummary& s) {
    return *std::max_element(s.peak_torque_Nm.begin(), s.peak_torque_Nm.end());
  };
  CHECK(peak(limited.nominal.steps[3]) > 2 * peak(limited.nominal.steps[0]));
}

// MODEL.md §7, velocity: the limit is judged on the continuous spline. A
// motion whose joint velocity peaks between two samples: the exact peak
// (the roots of qddot, engine/spline/speed_peaks.h) agrees with a 2 us
// sampling, lies above every 5 ms sample, and a limit between the two is
// broken.
TEST_CASE("a joint velocity that peaks between samples is judged by its exact peak") {
  RunSpec s = ResolveRunSpec({{"robot", "conventional"}});
  const std::vector<double> free = MakeInitialGuess(InitialGuess::kHoldExtend, s.sim.layout,
                                                    s.sim.q_start, s.sim.q_final);
  const JointSplines splines = MakeJointSplines(s.sim);
  const Trajectory<double> tr = SimulateMotion(s, free);
  bool between = false;
  for (int j = 0; j < 3; ++j) {
    const std::vector<double> ctrl = splines.ControlPoints(j, s.sim.q_start, free.data(), s.sim.q_final);
    double fine = 0, sampled = 0;
    for (double t = 0; t <= s.sim.t_final_s; t += 2e-6) {
      fine = std::max(fine, std::abs(splines.basis().Value(ctrl, t, 1)));
    }
    for (int k = 0; k <= tr.num_steps; ++k) sampled = std::max(sampled, std::abs(tr.v[k](3 + j)));
    const SpeedPeak peak = MaxSpeed(splines.basis(), ctrl.data());
    CHECK(std::abs(peak.velocity) == doctest::Approx(fine).epsilon(1e-9));
    CHECK(std::abs(peak.velocity) >= sampled - 1e-12);
    CHECK(tr.peak_velocity_radps[j] == std::abs(peak.velocity));
    if (std::abs(peak.velocity) > sampled * (1 + 1e-4)) {
      between = true;
      // A limit between the samples' maximum and the exact peak is broken.
      s.limits.velocity_radps = 0.5 * (sampled + std::abs(peak.velocity)) / 1.01;
      const MotionSummary m = Summarize(s, s.Model(), tr);
      CHECK_FALSE(m.feasibility.feasible);
      CHECK(Mentions(m.feasibility, std::string(kJointNames[j]) + " velocity"));
      s.limits.velocity_radps = 20;
    }
  }
  CHECK(between);  // the motion does peak between samples at some joint
}

// MODEL.md §7, no impacts: the state at which a point leaves the ground
// carries the last contact step's velocity (the step's error, zero in the
// limit), so its downward speed is not an approach; a descent after it is.
TEST_CASE("a heel or toe leaving the ground is not an approach; a descent after it is") {
  RunSpec spec;
  Trajectory<double> tr = HeldSquat(&spec);
  const int from = 20, to = 30;  // the toe is free over steps [from, to), the heel loaded
  REQUIRE(tr.impulse[from - 1](2) > 0);
  REQUIRE(tr.impulse[to](2) > 0);
  for (int k = from; k < to; ++k) {
    tr.impulse[k](2) = tr.impulse[k](3) = 0;
    tr.gap[k](1) = 1e-3 * (k - from) / (to - from);  // rises to 0.9 mm
    tr.contact_vel[k](1) = 0.01;
  }
  tr.gap[from](1) = 0;
  tr.contact_vel[from](1) = -5e-4;  // the departure state, moving down at 5 v_td
  tr.contact_vel[to](1) = 0;
  FeasibilityLimits limits = spec.limits;
  limits.jumps = -1;  // a held squat has none
  const MotionSummary left = Summarize(limits, spec.Model(), tr);
  CHECK_FALSE(Mentions(left.feasibility, "toe"));  // (the held squat's trunk is not upright at t_f)
  CHECK(left.max_touchdown_speed_mps == 0);
  CHECK(left.jumps == 0);
  // The step after it, still in the zone and moving down: a near miss.
  tr.gap[from + 1](1) = 5e-5;
  tr.contact_vel[from + 1](1) = -5e-4;
  const MotionSummary descent = Summarize(limits, spec.Model(), tr);
  CHECK(descent.feasibility.violation > left.feasibility.violation + 0.04 - 1e-9);  // (5e-4 - 1e-4) per cm/s
  CHECK(descent.max_touchdown_speed_mps == doctest::Approx(5e-4));
  CHECK(Mentions(descent.feasibility, "toe passes within 0.1 mm of the ground"));
}
