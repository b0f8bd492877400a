// The motor models (engine/motor/motor.h): the torque-speed line and power
// cap by hand, the feasibility rule on both sides of the line, the reflected
// rotor inertia against a hand computation, and exact gradients through both.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/motor/motor.h"
#include "engine/pipeline/optimize.h"
#include "engine/search/initial_guess.h"
#include "engine/spec/run_motion.h"

using namespace jumpsweep;
using nlohmann::json;

namespace {

Motors Linear(double stall, double no_load, double power = 0) {
  Motors m;
  m.model = MotorModel::kLinear;
  m.torque_Nm = {stall, stall, stall};
  m.no_load_speed_radps = {no_load, no_load, no_load};
  m.power_W = {power, power, power};
  return m;
}

// A motion away from every optimum (a start of the local stage).
std::vector<double> SomeMotion(const RunSpec& spec) {
  return MakeStart(4, 99, 0.1, spec.sim.layout, spec.sim.q_start, spec.sim.q_final);
}

bool HasTorqueViolation(const Feasibility& f) {
  for (const std::string& v : f.violations) {
    if (v.find("torque") != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("the box, the line and the power cap, by hand") {
  const Motors box;
  for (const double w : {-50.0, 0.0, 13.0}) {
    CHECK(TorqueRange(box, 1, w).lower == -20.0);
    CHECK(TorqueRange(box, 1, w).upper == 20.0);
  }
  const Motors line = Linear(20, 40);
  // Driving forward at 10 rad/s: 20 (1 - 10/40) = 15 N m; braking: the stall torque.
  CHECK(TorqueRange(line, 0, 10.0).upper == doctest::Approx(15.0));
  CHECK(TorqueRange(line, 0, 10.0).lower == -20.0);
  CHECK(TorqueRange(line, 2, -10.0).lower == doctest::Approx(-15.0));
  CHECK(TorqueRange(line, 2, -10.0).upper == 20.0);
  // At rest the line is the stall torque both ways; past no-load it can only brake.
  CHECK(TorqueRange(line, 1, 0.0).upper == 20.0);
  CHECK(TorqueRange(line, 1, 0.0).lower == -20.0);
  CHECK(TorqueRange(line, 1, 50.0).upper == doctest::Approx(-5.0));
  // A 100 W cap: P / omega = 10 N m at 10 rad/s is below the line's 15.
  const Motors capped = Linear(20, 40, 100);
  CHECK(TorqueRange(capped, 0, 10.0).upper == doctest::Approx(10.0));
  CHECK(TorqueRange(capped, 0, -10.0).lower == doctest::Approx(-10.0));
  CHECK(TorqueRange(capped, 0, 2.0).upper == doctest::Approx(19.0));  // the line binds: 19 < 50
  CHECK(TorqueExcess(capped, 0, 12.0, 10.0) == doctest::Approx(2.0));
  CHECK(TorqueExcess(capped, 0, -20.0, 10.0) == 0.0);  // braking
  // Scaled: torque and power, not the no-load speed.
  const Motors s = capped.Scaled(0.5);
  CHECK(s.torque_Nm[1] == 10.0);
  CHECK(s.power_W[1] == 50.0);
  CHECK(s.no_load_speed_radps[1] == 40.0);
}

TEST_CASE("a motion is torque-feasible under the line exactly when tau <= tau_s (1 - omega / omega_0)") {
  const json keys = {{"robot", "conventional"}, {"limits.motor", "linear"}, {"limits.no_load_speed", 40}};
  const RunSpec spec = ResolveRunSpec(keys);
  const auto x = SomeMotion(spec);
  const Trajectory<double> tr = SimulateMotion(spec, x);
  REQUIRE(tr.ok);
  // The motor scale the motion needs, and where, by hand from the trajectory.
  double need = 0;
  int at_k = -1, at_j = -1;
  for (int k = 0; k < tr.num_steps; ++k) {
    for (int j = 0; j < 3; ++j) {
      const double tau = tr.tau[k](j);
      const double w = 0.5 * (tr.v[k](3 + j) + tr.v[k + 1](3 + j));
      const bool driving = tau * w > 0;
      const double bound = driving ? 20.0 * (1 - std::abs(w) / 40.0) : 20.0;
      REQUIRE(bound > 0);
      if (std::abs(tau) / bound > need) need = std::abs(tau) / bound, at_k = k, at_j = j;
    }
  }
  const MotionSummary s = Summarize(spec, spec.Model(), tr);
  CHECK(s.feasibility.torque_ratio == doctest::Approx(need).epsilon(1e-12));
  MESSAGE("motor scale needed " << need << " at step " << at_k << ", joint " << at_j);
  // The binding point must be on the line (driving at speed), not at the stall torque.
  const double w = 0.5 * (tr.v[at_k](3 + at_j) + tr.v[at_k + 1](3 + at_j));
  CHECK(tr.tau[at_k](at_j) * w > 0);
  CHECK(std::abs(w) > 1.0);
  // The stall torque that puts that point exactly on the (1.01 x) line, and a hair either side.
  const double stall = 20.0 * need / 1.01;
  for (const double f : {1 + 1e-7, 1 - 1e-7}) {
    json k = keys;
    k["limits.torque"] = stall * f;
    const RunSpec at = ResolveRunSpec(k);
    const Feasibility fe = Summarize(at, at.Model(), SimulateMotion(at, x)).feasibility;
    CAPTURE(f);
    CHECK(HasTorqueViolation(fe) == (f < 1));
  }
  // The same stall torque as a box passes: the line is the stricter bound.
  json b = keys;
  b.erase("limits.motor");
  b.erase("limits.no_load_speed");
  b["limits.torque"] = stall * (1 - 1e-7);
  const RunSpec box = ResolveRunSpec(b);
  CHECK_FALSE(HasTorqueViolation(Summarize(box, box.Model(), SimulateMotion(box, x)).feasibility));
}

TEST_CASE("a power cap binds where tau omega exceeds it while driving") {
  const json keys = {{"robot", "conventional"}};
  const RunSpec spec = ResolveRunSpec(keys);
  const auto x = SomeMotion(spec);
  const Trajectory<double> tr = SimulateMotion(spec, x);
  double peak = 0;  // the largest driving power tau x mean rate over a step, W
  for (int k = 0; k < tr.num_steps; ++k) {
    for (int j = 0; j < 3; ++j) {
      peak = std::max(peak, tr.tau[k](j) * 0.5 * (tr.v[k](3 + j) + tr.v[k + 1](3 + j)));
    }
  }
  REQUIRE(peak > 1.0);
  for (const double f : {1 + 1e-7, 1 - 1e-7}) {
    json k = keys;
    k["limits.power"] = peak * f / 1.01;
    const RunSpec at = ResolveRunSpec(k);
    CAPTURE(f);
    CHECK(HasTorqueViolation(Summarize(at, at.Model(), SimulateMotion(at, x)).feasibility) == (f < 1));
  }
}

TEST_CASE("reflected rotor inertia adds I_r qddot to the motor torques and leaves the motion alone") {
  const RunSpec plain = ResolveRunSpec({{"robot", "biarticular"}});
  const RunSpec geared =
      ResolveRunSpec({{"robot", "biarticular"}, {"motor.rotor_inertia", {0.01, 0.02, 0.03}}});
  const auto x = SomeMotion(plain);
  const Trajectory<double> a = SimulateMotion(plain, x), b = SimulateMotion(geared, x);
  REQUIRE(a.ok);
  REQUIRE(b.ok);
  const double I[3] = {0.01, 0.02, 0.03}, h = a.dt_s;
  double largest = 0;
  for (int k = 0; k < a.num_steps; ++k) {
    CHECK(b.q[k + 1] == a.q[k + 1]);
    CHECK(b.impulse[k] == a.impulse[k]);
    for (int j = 0; j < 3; ++j) {
      // By hand: the step's joint acceleration (qdot(t_{k+1}) - qdot(t_k)) / h.
      const double qdd = (a.v[k + 1](3 + j) - a.v[k](3 + j)) / h;
      CHECK(b.tau[k](j) - a.tau[k](j) == doctest::Approx(I[j] * qdd).epsilon(1e-9).scale(1e-9));
      largest = std::max(largest, std::abs(I[j] * qdd));
    }
  }
  CHECK(largest > 0.1);  // the term is not negligible on this motion, N m
}

TEST_CASE("exact Jacobian matches central differences through the line, the cap and the rotor") {
  // A weak motor, so that the torque residuals are active where the line
  // and the power cap bind; a rotor inertia, so that the torques carry I_r qddot.
  const RunSpec spec = ResolveRunSpec({{"robot", "biarticular"},
                                       {"limits.motor", "linear"},
                                       {"limits.torque", 8.0},
                                       {"limits.no_load_speed", 25.0},
                                       {"limits.power", 60.0},
                                       {"motor.rotor_inertia", {0.002, 0.004, 0.003}}});
  const auto x = SomeMotion(spec);
  const MotionSummary s = Summarize(spec, spec.Model(), SimulateMotion(spec, x));
  REQUIRE(s.feasibility.torque_ratio > 1.2);  // the torque residuals are active
  const GradientCheck g = CheckGradient(spec, x, 1e-6);
  MESSAGE("max relative error " << g.max_relative_error << " (parameter " << g.worst_parameter
                                << "), " << g.switch_parameters.size() << " at switches");
  CHECK(g.switch_parameters.size() <= 7);
  CHECK(g.max_relative_error < 1e-4);
}
