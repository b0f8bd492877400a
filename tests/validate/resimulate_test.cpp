// Re-simulation of a motion (engine/validate/resimulate.*): the time
// stepping converges at first order (MODEL.md §4, §9), and the robustness
// scenarios perturb what they name.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/spec/run_motion.h"
#include "engine/search/initial_guess.h"
#include "engine/sim/simulate_double.h"
#include "engine/validate/resimulate.h"

#include "tests/hold_motion.h"

using namespace jumpsweep;
using namespace jumpsweep::validate;

namespace {

std::vector<double> Hold(RunSpec* s) { return testing::HoldMotion(s); }

}  // namespace

TEST_CASE("the observed order recovers p from exact power laws and refuses non-asymptotic data") {
  for (double p : {1.0, 2.0, 0.5}) {
    const auto J = [p](double h) { return 0.3 + 0.7 * std::pow(h, p); };
    CHECK(ObservedOrder(J(0.005), J(0.0025), J(0.00125)) == doctest::Approx(p).epsilon(1e-9));
  }
  CHECK(std::isnan(ObservedOrder(1.0, 1.0, 1.0)));   // no change at all
  CHECK(std::isnan(ObservedOrder(1.0, 2.0, 1.0)));   // differences change sign
}

// A robot thrown clear of the ground with its joints held is a rigid body in
// flight: its COM height at t_f is exactly z0 + v0 t_f - g t_f^2 / 2. The
// step of MODEL.md §4 propagates the linear momentum exactly and moves the
// base by the trapezoidal rule, exact for a constant acceleration: the COM
// is on the parabola to rounding at every step size. (The plain
// semi-implicit Euler step, q += h v after v += h a, was off by g t_f h / 2:
// 7.4 mm at h = 5 ms.)
TEST_CASE("a ballistic flight's COM is exact at every step size") {
  RunSpec s = ResolveRunSpec({{"robot", "conventional"}});
  const std::vector<double> free = Hold(&s);
  s.sim.initial_lift_m = 0.5;
  s.sim.initial_vz_mps = 1.0;
  s.sim.t_final_s = 0.3;  // apex at 0.1 s, still 0.4 m up at t_f
  for (const Resimulation& r : StepSizeStudy(s, free, {1, 2, 4, 8}).steps) {
    REQUIRE(r.ok);
    const RobotModel model = r.spec.Model();
    const Trajectory<double> tr = SimulateMotion(r.spec, free);
    const double T = s.sim.t_final_s, g = model.gravity_mps2;
    const double exact = tr.com[0](1) + s.sim.initial_vz_mps * T - g * T * T / 2;
    CHECK(std::abs(tr.com.back()(1) - exact) < 1e-12);
  }
}

// A jump with contact (the hold-extend guess: squat held, then an explosive
// extension and a take-off). At h = 5 ms its take-off falls on the step
// grid (0.190 s; 0.1925 s at every finer step), which costs 1.3 % of its
// low 8 cm height; from h/2 on, J_perf is within 0.2 % of its value at h/16, and the
// differences shrink as h halves. (With the plain Stewart-Trinkle step the
// height at h was 13 % above its value at h/16, converging at first order.)
TEST_CASE("a jump's height converges in h") {
  RunSpec s = ResolveRunSpec({{"robot", "conventional"}});
  const std::vector<double> free =
      MakeInitialGuess(InitialGuess::kHoldExtend, s.sim.layout, s.sim.q_start, s.sim.q_final);
  const StepStudy study = StepSizeStudy(s, free, {1, 2, 4, 8, 16});
  std::vector<double> J;
  for (const Resimulation& r : study.steps) {
    REQUIRE(r.ok);
    REQUIRE(r.summary.jumps == 1);
    J.push_back(r.summary.performance);
  }
  MESSAGE("heights at h .. h/16: " << J[0] << " " << J[1] << " " << J[2] << " " << J[3] << " " << J[4]);
  const double ref = J[4];
  CHECK(std::abs(J[0] - ref) < 0.015 * ref);
  for (int i = 1; i < 4; ++i) CHECK(std::abs(J[i] - ref) < 2e-3 * ref);
  for (int i = 0; i + 1 < 4; ++i) CHECK(std::abs(J[i + 1] - ref) < std::abs(J[i] - ref));
}

// The step study is the judge's ladder: every step's verdict and value are
// those of JudgeOnLadder (one implementation of the rules), and the study's
// verdict is the ladder's (the drift rule included).
TEST_CASE("the step study is the judge's ladder") {
  const RunSpec s = ResolveRunSpec({{"robot", "conventional"}});
  const std::vector<double> free =
      MakeInitialGuess(InitialGuess::kHoldExtend, s.sim.layout, s.sim.q_start, s.sim.q_final);
  const StepStudy study = StepSizeStudy(s, free);
  const LadderJudgement j =
      JudgeOnLadder(s.Model(), StepLadder(s.sim, FullLadder()), s.limits, free.data());
  REQUIRE(study.steps.size() == 4);
  for (int i = 0; i < 4; ++i) {
    CHECK(study.steps[i].spec.sim.dt_s == s.sim.dt_s / FullLadder()[i]);
    CHECK(study.steps[i].summary.performance == j.steps[i].performance);
    CHECK(study.steps[i].feasible == j.steps[i].feasibility.feasible);
    // A step alone is what `simulate` at that step judges at h.
    RunSpec at = s;
    at.sim.dt_s = s.sim.dt_s / FullLadder()[i];
    const Trajectory<double> tr = SimulateMotion(at, free);
    CHECK(Summarize(at, at.Model(), tr).performance == j.steps[i].performance);
  }
  CHECK(study.ladder.feasible == j.feasible);
  CHECK(study.ladder.drift == j.drift);
}

TEST_CASE("robustness scenarios perturb exactly what they name") {
  const RunSpec bi = ResolveRunSpec({{"robot", "biarticular"}});
  const auto sc = RobustnessScenarios(bi);
  REQUIRE(sc.size() == 2 + 8 + 2 + 2);
  CHECK(sc[0].first == "friction=0.4");
  CHECK(sc[0].second.sim.friction == 0.4);
  CHECK(sc[2].first == "mass.trunk+5%");
  CHECK(sc[2].second.masses.trunk_kg == doctest::Approx(1.05 * bi.masses.trunk_kg));
  CHECK(sc[2].second.masses.thigh_kg == bi.masses.thigh_kg);
  CHECK(sc[2].second.Model().inertia_kgm2[kTrunk] ==
        doctest::Approx(1.05 * bi.Model().inertia_kgm2[kTrunk]));
  CHECK(sc[10].first == "stiffness+10%");
  CHECK(sc[10].second.spring.stiffness_N_per_m == doctest::Approx(11000));
  CHECK(sc[12].first == "activation+2deg");
  CHECK(sc[12].second.spring.activation_angle_rad == doctest::Approx(-88 * M_PI / 180));
  // The conventional robot has no spring to perturb.
  CHECK(RobustnessScenarios(ResolveRunSpec({{"robot", "conventional"}})).size() == 10);
}
