// The MuJoCo replay (engine/validate/mujoco_replay.*): a standing motion
// against jumpsweep's static contact forces and torques, and a jump.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/spec/run_motion.h"
#include "engine/search/initial_guess.h"
#include "engine/sim/simulate_double.h"
#include "engine/sim/summary.h"
#include "engine/validate/mujoco_replay.h"

using namespace jumpsweep;
using namespace jumpsweep::validate;

namespace {

// Free points at q_start and q_final = q_start: the joints never move.
std::vector<double> Hold(RunSpec* s) {
  s->sim.q_final = s->sim.q_start;
  std::vector<double> x;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < s->sim.layout.num_free; ++i) x.push_back(s->sim.q_start[j]);
  return x;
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
  const std::vector<double> free = Hold(&s);
  const Trajectory<double> tr = SimulateMotion(s, free);
  REQUIRE(tr.ok);
  const MujocoReplay mj = ReplayInMujoco(s, free);
  REQUIRE_MESSAGE(mj.ok, mj.error);
  const double h = s.sim.dt_s;
  for (int k = 0; k < tr.num_steps; k += 10) {
    CAPTURE(k);
    CHECK(std::abs(mj.normal_force[k][0] - tr.impulse[k](0) / h) < 0.1);
    CHECK(std::abs(mj.normal_force[k][1] - tr.impulse[k](2) / h) < 0.1);
    for (int j = 0; j < 3; ++j) CHECK(std::abs(mj.tau[k][j] - tr.tau[k](j)) < 0.02);
  }
  CHECK(mj.normal_force[0][0] == doctest::Approx(5.70).epsilon(0.02));
  CHECK(mj.normal_force[0][1] == doctest::Approx(37.72).epsilon(0.005));
  CHECK(mj.jumps == 0);
  CHECK(mj.max_tracking_error_rad < 1e-3);
  CHECK(mj.max_penetration_m < 1e-4);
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
  CHECK(std::abs(c.mujoco_takeoff_time_s - c.takeoff_time_s) <= s.sim.dt_s);
  CHECK(c.mujoco_jump_height_m == doctest::Approx(fine_sum.jump_height_m).epsilon(0.10));
  for (int j = 0; j < 3; ++j) CHECK(c.torque_rms_diff_Nm[j] < 0.5);
  CHECK(c.max_tracking_error_rad < 2e-3);
  // The spring engages at the same knee angle, so at the same time.
  REQUIRE(mj.spring_engaged);
  CHECK(mj.engage_time_s == doctest::Approx(tr.engage_time_s).epsilon(0.01));
}
