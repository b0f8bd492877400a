// The MuJoCo replay (engine/validate/mujoco_replay.*): a standing motion
// against jumpsweep's static contact forces and torques, and a jump.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "engine/spec/run_motion.h"
#include "engine/search/initial_guess.h"
#include "engine/sim/simulate_double.h"
#include "engine/sim/summary.h"
#include "engine/validate/motor_limits.h"
#include "engine/validate/mujoco_model.h"
#include "engine/validate/mujoco_replay.h"

#include "tests/hold_motion.h"

using namespace jumpsweep;
using namespace jumpsweep::validate;

namespace {

std::vector<double> Hold(RunSpec* s) { return testing::HoldMotion(s); }

// The squat held for t_f in jumpsweep and in MuJoCo: every 10th step's heel
// and toe normal forces within 0.1 N and joint torques within 0.02 N m (the
// tolerances of the test below). Returns the MuJoCo replay.
MujocoReplay StandingInBothEngines(RunSpec* s) {
  const std::vector<double> free = Hold(s);
  const Trajectory<double> tr = SimulateMotion(*s, free);
  REQUIRE(tr.ok);
  MujocoReplay mj = ReplayInMujoco(*s, free);
  REQUIRE_MESSAGE(mj.ok, mj.error);
  const double h = s->sim.dt_s;
  for (int k = 0; k < tr.num_steps; k += 10) {
    CAPTURE(k);
    CHECK(std::abs(mj.normal_force[k][0] - tr.impulse[k](0) / h) < 0.1);
    CHECK(std::abs(mj.normal_force[k][1] - tr.impulse[k](2) / h) < 0.1);
    for (int j = 0; j < 3; ++j) CHECK(std::abs(mj.tau[k][j] - tr.tau[k](j)) < 0.02);
  }
  return mj;
}

}  // namespace

// Holding the squat is static equilibrium (MODEL.md §4: heel 5.70 N, toe
// 37.72 N; torques -2.37, 3.59, -3.20 N m). Statics is exact in both
// engines; what separates them is geometry: MuJoCo's soft contact settles
// ~0.02 mm into the floor and the servo deflects by tau / kp ~ 0.2 mrad,
// which moves the COM by ~5e-5 m over the 0.1 m from the COM's foot point
// to the toe: ~43.4 N x 5e-5 / 0.1 = 0.02 N of heel/toe split and ~m g x
// 5e-5 m = 0.002 N m of torque. Tolerances: 0.1 N (0.25 % of body weight)
// and 0.02 N m (0.1 % of the 20 N m limit).
TEST_CASE("a standing motion replayed in MuJoCo has jumpsweep's static forces and torques") {
  RunSpec s = ResolveRunSpec({{"robot", "conventional"}});
  const MujocoReplay mj = StandingInBothEngines(&s);
  CHECK(mj.normal_force[0][0] == doctest::Approx(5.70).epsilon(0.02));
  CHECK(mj.normal_force[0][1] == doctest::Approx(37.72).epsilon(0.005));
  CHECK(mj.jumps == 0);
  CHECK(mj.flights.empty());
  CHECK(mj.max_tracking_error_rad < 1e-3);
  CHECK(mj.max_penetration_m < 1e-4);
  // The squat's trunk leans 40 deg forward (MODEL.md §1), and a foot at rest
  // on the floor does not slide (the soft contact creeps by < 1 um here).
  CHECK(mj.final_trunk_angle_deg == doctest::Approx(-40.0).epsilon(0.002));
  CHECK(mj.slip_m[0] < 1e-6);
  CHECK(mj.slip_m[1] < 1e-6);
  CHECK(mj.peak_normal_force_N[1] == doctest::Approx(37.72).epsilon(0.005));
}

// The MJCF is built from the run's own leg (leg.* keys): on a leg unlike the
// paper's (short thigh, long calf, a long foot mostly ahead of the ankle, rod
// inertias, its own stable squat), MuJoCo's standing forces and torques are
// jumpsweep's, within the tolerances above.
TEST_CASE("a standing motion on a non-default leg: MuJoCo's forces and torques are jumpsweep's") {
  RunSpec s = ResolveRunSpec({{"robot", "biarticular"}, {"leg.thigh", 0.21}, {"leg.calf", 0.30},
                              {"leg.heel", 0.06}, {"leg.toe", 0.16}, {"leg.inertia", "rod"},
                              {"leg.start", "stable-squat"}});
  const MujocoReplay mj = StandingInBothEngines(&s);
  // The stable squat stands on both contacts: its COM is 86.9 % of the way
  // from heel to toe, as Table I's squat has it, so the heel carries ~13 %.
  CHECK(mj.normal_force[0][0] > 2.0);
  CHECK(mj.normal_force[0][1] > 20.0);
  CHECK(mj.max_tracking_error_rad < 1e-3);
  CHECK(mj.slip_m[0] < 1e-6);
}

// A jump (the hold-extend guess): jumpsweep at h = 5 ms is 0.0897 m, and
// converges at first order to ~0.0795 m (0.0796 m at h/64); MuJoCo's soft
// contact gives ~0.082-0.083 m over its own step and contact stiffness. The
// replay must take off at the same time (within one 5 ms step), track the
// joints to 2 mrad, and give torques within 0.5 N m RMS (2.5 % of the
// limit) and a height within 10 % of jumpsweep's at h/4 (0.0820 m), where
// its discretization error is ~3 %.
TEST_CASE("a jump replayed in MuJoCo takes off with jumpsweep's torques") {
  RunSpec s = ResolveRunSpec({{"robot", "biarticular"}});
  const std::vector<double> free =
      MakeInitialGuess(InitialGuess::kHoldExtend, s.sim.layout, s.sim.q_start, s.sim.q_final);
  const RobotModel model = s.Model();
  const Trajectory<double> tr = SimulateMotion(s, free);
  const MotionSummary sum = Summarize(s, model, tr);
  const MujocoReplay mj = ReplayInMujoco(s, free);
  REQUIRE_MESSAGE(mj.ok, mj.error);
  const ReplayComparison c = CompareReplay(s, tr, sum, mj);
  RunSpec fine = s;
  fine.sim.dt_s = s.sim.dt_s / 4;
  const MotionSummary fine_sum = Summarize(fine, model, SimulateMotion(fine, free));
  MESSAGE("height " << c.jump_height_m << " (h/4 " << fine_sum.jump_height_m << ") vs MuJoCo "
                    << c.mujoco_jump_height_m << "; take-off " << c.takeoff_time_s << " vs "
                    << c.mujoco_takeoff_time_s << "; torque RMS " << c.torque_rms_diff_Nm[0] << " "
                    << c.torque_rms_diff_Nm[1] << " " << c.torque_rms_diff_Nm[2]);
  CHECK(mj.jumps == 1);
  // Within one step of the grid (1e-12: the times are k h in floating point).
  CHECK(std::abs(c.mujoco_takeoff_time_s - c.takeoff_time_s) <= s.sim.dt_s + 1e-12);
  CHECK(c.mujoco_jump_height_m == doctest::Approx(fine_sum.jump_height_m).epsilon(0.10));
  for (int j = 0; j < 3; ++j) CHECK(c.torque_rms_diff_Nm[j] < 0.5);
  CHECK(c.max_tracking_error_rad < 2e-3);
  // The spring engages at the same knee angle, so at the same time.
  REQUIRE(mj.spring_engaged);
  CHECK(mj.engage_time_s == doctest::Approx(tr.engage_time_s).epsilon(0.01));
}

// ---- Torque-limited replays (MODEL.md §11) ----

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

// A slow motion inside every limit: the engine's linear initial guess
// (straight lines from q_start to q_final in control-point space), which
// stands up in 0.5 s with peak torques of 10-12 N m (limit 20) and rates
// of 5 rad/s (limit 20), never leaving the ground.
std::vector<double> SlowMotion(const RunSpec& s) {
  return MakeInitialGuess(InitialGuess::kLinear, s.sim.layout, s.sim.q_start, s.sim.q_final);
}

// A hard landing, made by hand: hip, knee and ankle flex further at once
// (hip 1.92 -> 2.15 rad, knee -2.09 -> -2.46 rad, ankle 0.87 -> 1.07 rad
// in the first two free points), pulling the foot off the ground while the
// body falls (an unweighting flight from 20 to 60 ms in jumpsweep at
// h = 5 ms); then the leg extends into the landing and on to a jump.
// jumpsweep's rigid landing needs 21.8, 28.6, 31.2 N m (hip, knee, ankle),
// up to 1.6 x the 20 N m limit, as the paper's optima do at their landing.
std::vector<double> HardLanding() {
  return {2.15, 2.15, 1.5, 0.5, 0.175,  -2.46, -2.46, -1.5, -0.3, -0.262,  1.07, 1.07, 0.0, -1.0, -1.047};
}

MujocoSettings Limited(double limit_Nm = 0) {
  MujocoSettings m;
  m.torque_limited = true;
  m.torque_limit_Nm = limit_Nm;
  return m;
}

double MaxOf(const std::array<double, 3>& x) { return *std::max_element(x.begin(), x.end()); }

}  // namespace

TEST_CASE("a motion inside every limit tracks within 0.1 deg with and without torque limits") {
  const RunSpec s = ResolveRunSpec({{"robot", "conventional"}});
  const std::vector<double> free = SlowMotion(s);
  const MotionSummary sum = Summarize(s, s.Model(), SimulateMotion(s, free));
  REQUIRE(MaxOf(sum.peak_torque_Nm) < 0.7 * s.limits.motors.torque_Nm[0]);  // the premise: inside the limits
  const MujocoReplay lim = ReplayInMujoco(s, free, Limited());
  const MujocoReplay unl = ReplayInMujoco(s, free);
  REQUIRE_MESSAGE(lim.ok, lim.error);
  REQUIRE_MESSAGE(unl.ok, unl.error);
  MESSAGE("tracking (deg) limited " << lim.tracking_error_rad[0] / kDeg << " " << lim.tracking_error_rad[1] / kDeg
          << " " << lim.tracking_error_rad[2] / kDeg << ", unlimited " << unl.max_tracking_error_rad / kDeg
          << "; heights " << lim.jump_height_m << " " << unl.jump_height_m << " (jumpsweep "
          << sum.jump_height_m << "); steps " << lim.timestep_s << " " << unl.timestep_s
          << "; trunk " << lim.final_trunk_angle_deg << " (jumpsweep " << sum.feasibility.final_trunk_angle_deg
          << "); slip " << lim.slip_m[0] << " " << lim.slip_m[1] << "; flights " << lim.flights.size());
  CHECK(lim.torque_limited);
  CHECK_FALSE(unl.torque_limited);
  CHECK(lim.max_tracking_error_rad < 0.1 * kDeg);
  CHECK(unl.max_tracking_error_rad < 0.1 * kDeg);
  CHECK(std::abs(lim.jump_height_m - unl.jump_height_m) < 1e-3);
  for (int j = 0; j < 3; ++j) {
    CHECK(lim.time_at_limit_s[j] == 0);
    CHECK(unl.time_at_limit_s[j] == 0);
  }
  CHECK(lim.flights.empty());  // it never leaves the ground, as in jumpsweep
  CHECK(lim.touchdowns == 0);
}

TEST_CASE("a hard landing saturates a torque-limited servo and tracks worse than a motion inside the limits") {
  const RunSpec s = ResolveRunSpec({{"robot", "conventional"}});
  const std::vector<double> hard = HardLanding();
  const MotionSummary sum = Summarize(s, s.Model(), SimulateMotion(s, hard));
  REQUIRE(sum.unweightings >= 1);  // the premise: an unweighting flight, then a landing
  const MujocoReplay slow = ReplayInMujoco(s, SlowMotion(s), Limited());
  const MujocoReplay lim = ReplayInMujoco(s, hard, Limited());
  const MujocoReplay unl = ReplayInMujoco(s, hard);
  REQUIRE_MESSAGE(slow.ok, slow.error);
  REQUIRE_MESSAGE(lim.ok, lim.error);
  REQUIRE_MESSAGE(unl.ok, unl.error);
  MESSAGE("at the limit (s) " << lim.time_at_limit_s[0] << " " << lim.time_at_limit_s[1] << " "
          << lim.time_at_limit_s[2] << "; tracking (deg) " << lim.tracking_error_rad[0] / kDeg << " "
          << lim.tracking_error_rad[1] / kDeg << " " << lim.tracking_error_rad[2] / kDeg << " vs slow "
          << slow.max_tracking_error_rad / kDeg << "; unlimited peak " << unl.peak_servo_torque_Nm[0] << " "
          << unl.peak_servo_torque_Nm[1] << " " << unl.peak_servo_torque_Nm[2] << "; heights "
          << lim.jump_height_m << " " << unl.jump_height_m << "; flights " << lim.flights.size() << " ("
          << lim.unweightings << " unweighting, " << lim.jumps << " jumps, " << lim.touchdowns
          << " touchdowns), steps " << lim.timestep_s << " " << unl.timestep_s);
  CHECK(MaxOf(lim.time_at_limit_s) > 0);
  CHECK(lim.max_tracking_error_rad > slow.max_tracking_error_rad);
  // The servo never exceeds its limit; unlimited, the landing needs more.
  for (int j = 0; j < 3; ++j) CHECK(lim.peak_servo_torque_Nm[j] <= 1.01 * s.limits.motors.torque_Nm[j] + 1e-9);
  CHECK(MaxOf(unl.peak_servo_torque_Nm) > 1.01 * s.limits.motors.torque_Nm[0]);
  CHECK(MaxOf(unl.time_at_limit_s) > 0);  // unlimited: time beyond the motor's range
  // The unweighting flight and its touchdown are counted as jumpsweep counts them.
  CHECK(lim.unweightings >= 1);
  CHECK(lim.touchdowns >= 1);
}

TEST_CASE("torque-limited and unlimited replays agree when the limit is far above the torque needed") {
  const RunSpec s = ResolveRunSpec({{"robot", "conventional"}});
  const std::vector<double> hard = HardLanding();
  const MujocoReplay high = ReplayInMujoco(s, hard, Limited(1e4));
  const MujocoReplay unl = ReplayInMujoco(s, hard);
  REQUIRE_MESSAGE(high.ok, high.error);
  REQUIRE_MESSAGE(unl.ok, unl.error);
  CHECK(high.torque_limited);
  CHECK(high.timestep_s == unl.timestep_s);
  CHECK(high.jump_height_m == doctest::Approx(unl.jump_height_m).epsilon(1e-9));
  for (int j = 0; j < 3; ++j) {
    CHECK(high.tracking_error_rad[j] == doctest::Approx(unl.tracking_error_rad[j]).epsilon(1e-9));
    CHECK(high.time_at_limit_s[j] == 0);
  }
}

// From a first step of 0.5 ms: unlimited, the explicit servo is unstable
// there and at 0.25 and 0.125 ms (bad qacc); torque-limited it stays
// stable, the clamp bounding the servo, but is wrong by centimetres (0.082 m
// at 0.5 ms, 0.060 m at 0.25 ms, 0.052 m from 0.1 ms down). Either way the
// step chosen must be one whose halving no longer changes the height.
TEST_CASE("the chosen MuJoCo step is stable: halving it changes the height by less than the tolerance") {
  const RunSpec s = ResolveRunSpec({{"robot", "conventional"}});
  const std::vector<double> hard = HardLanding();
  for (const bool limited : {true, false}) {
    CAPTURE(limited);
    MujocoSettings settings = Limited();
    settings.torque_limited = limited;
    settings.max_timestep_s = 5e-4;
    const MujocoReplay chosen = ReplayInMujoco(s, hard, settings);
    REQUIRE_MESSAGE(chosen.ok, chosen.error);
    MujocoSettings half = settings;
    half.max_timestep_s = chosen.timestep_s / 2;
    const MujocoReplay finer = internal::ReplayOnce(s, hard, half);
    REQUIRE_MESSAGE(finer.ok, finer.error);
    MESSAGE("step " << chosen.timestep_s << " s after " << chosen.halvings << " halvings (change "
                    << chosen.step_change_m << " m); at half of it " << finer.jump_height_m << " vs "
                    << chosen.jump_height_m);
    CHECK(finer.timestep_s == doctest::Approx(chosen.timestep_s / 2));
    CHECK(chosen.step_change_m < settings.step_tolerance_m);
    CHECK(std::abs(finer.jump_height_m - chosen.jump_height_m) < settings.step_tolerance_m);
  }
}

// ---- Motor models in the replay (MODEL.md §7 "Actuators", §11) ----

TEST_CASE("a reflected rotor inertia is MuJoCo's armature: both engines' torques gain the same I_r qddot") {
  // The hold-extend jump with and without I_r = (0.02, 0.03, 0.02) kg m^2:
  // in each engine the torque difference is the rotor's I_r qddot, so the
  // two engines' differences agree even where their torques do not (soft
  // against rigid contact at the landing).
  RunSpec plain = ResolveRunSpec({{"robot", "biarticular"}});
  RunSpec geared = ResolveRunSpec({{"robot", "biarticular"}, {"motor.rotor_inertia", {0.02, 0.03, 0.02}}});
  const std::vector<double> free =
      MakeInitialGuess(InitialGuess::kHoldExtend, plain.sim.layout, plain.sim.q_start, plain.sim.q_final);
  const std::string xml = MakeMjcf(geared.Model(), geared.sim.friction, 0.0005, MujocoSettings{});
  CHECK(xml.find("armature=\"0.029999999999999999\"") != std::string::npos);  // the knee, to 17 digits
  const Trajectory<double> a = SimulateMotion(plain, free), b = SimulateMotion(geared, free);
  const MujocoReplay ma = ReplayInMujoco(plain, free), mb = ReplayInMujoco(geared, free);
  REQUIRE_MESSAGE(ma.ok, ma.error);
  REQUIRE_MESSAGE(mb.ok, mb.error);
  REQUIRE(ma.tau.size() == mb.tau.size());
  REQUIRE(static_cast<int>(ma.tau.size()) == a.num_steps);
  // RMS over the steps of (MuJoCo's difference - jumpsweep's difference),
  // against the size of the difference. MuJoCo's joints follow the splines
  // through the servo (kp, kv), so their acceleration is the spline's plus
  // the tracking error's: measured 5-12 % of the rotor torque. Without the
  // armature (or with it twice) the error would be 100 %.
  for (int j = 0; j < 3; ++j) {
    double err = 0, size = 0;
    for (int k = 0; k < a.num_steps; ++k) {
      const double d_js = b.tau[k](j) - a.tau[k](j), d_mj = mb.tau[k][j] - ma.tau[k][j];
      err += (d_mj - d_js) * (d_mj - d_js);
      size += d_js * d_js;
    }
    err = std::sqrt(err / a.num_steps), size = std::sqrt(size / a.num_steps);
    MESSAGE(std::string(kJointNames[j]) << ": rotor torque RMS " << size << " N m, engines differ by " << err);
    CHECK(size > 0.2);
    CHECK(err < 0.2 * size);
  }
}

TEST_CASE("a torque-limited servo of a linear motor is clamped to the judged line at MuJoCo's joint rate") {
  const RunSpec s = ResolveRunSpec({{"limits.motor", "linear"}, {"limits.torque", 20.0},
                                    {"limits.no_load_speed", 40.0}, {"limits.power", 150.0}});
  const auto r = MotorTorqueRange(s, {10.0, -10.0, 0.0});
  // 1.01 x (20 (1 - 10/40)) = 15.15 driving, 1.01 x 20 braking; the cap 1.01 x 150 / 10 = 15.15.
  CHECK(r[0].hi == doctest::Approx(std::min(15.15, 15.15)));
  CHECK(r[0].lo == doctest::Approx(-20.2));
  CHECK(r[1].lo == doctest::Approx(-15.15));
  CHECK(r[1].hi == doctest::Approx(20.2));
  CHECK(r[2].lo == doctest::Approx(-20.2));
  CHECK(r[2].hi == doctest::Approx(20.2));
  const auto fast = MotorTorqueRange(s, {30.0, 0.0, 0.0});  // the cap binds: 1.01 x 150 / 30 = 5.05 < 5.05 + line
  CHECK(fast[0].hi == doctest::Approx(std::min(1.01 * 20 * (1 - 30.0 / 40), 1.01 * 150 / 30)));
}
