// Re-simulation of a motion (engine/validate/resimulate.*): the time
// stepping converges at first order (MODEL.md §4, §9), and the robustness
// scenarios perturb what they name.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/spec/run_motion.h"
#include "engine/search/initial_guess.h"
#include "engine/sim/simulate_double.h"
#include "engine/validate/resimulate.h"

using namespace jumpsweep;
using namespace jumpsweep::validate;

namespace {

std::vector<double> Hold(RunSpec* s) {
  s->sim.q_final = s->sim.q_start;
  std::vector<double> x;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < s->sim.layout.num_free; ++i) x.push_back(s->sim.q_start[j]);
  return x;
}

}  // namespace

TEST_CASE("the observed order recovers p from exact power laws and refuses non-asymptotic data") {
  for (double p : {1.0, 2.0, 0.5}) {
    const auto J = [p](double h) { return 0.3 + 0.7 * std::pow(h, p); };
    CHECK(ObservedOrder(J(0.005), J(0.0025), J(0.00125)) == doctest::Approx(p).epsilon(1e-9));
  }
  CHECK(std::isnan(ObservedOrder(1.0, 1.0, 1.0)));   // no change at all
  CHECK(std::isnan(ObservedOrder(1.0, 2.0, 1.0)));   // differences change sign
  CHECK(RichardsonLimit(0.3 + 0.005, 0.3 + 0.0025) == doctest::Approx(0.3));
}

// A robot thrown clear of the ground with its joints held is a rigid body in
// flight: its COM height at t_f is exactly z0 + v0 t_f - g t_f^2 / 2. The
// semi-implicit Euler step of MODEL.md §4 (v += h a, then q += h v) gives
// z_N = exact - g t_f h / 2: first order, the error halving with h.
TEST_CASE("a ballistic flight's COM error is first order in h") {
  RunSpec s = ResolveRunSpec({{"robot", "conventional"}});
  const std::vector<double> free = Hold(&s);
  s.sim.initial_lift_m = 0.5;
  s.sim.initial_vz_mps = 1.0;
  s.sim.t_final_s = 0.3;  // apex at 0.1 s, still 0.4 m up at t_f
  std::vector<double> err;
  for (const Resimulation& r : StepSizeStudy(s, free, {1, 2, 4, 8})) {
    REQUIRE(r.ok);
    const RobotModel model = r.spec.Model();
    const Trajectory<double> tr = SimulateMotion(r.spec, free);
    const double T = s.sim.t_final_s, g = model.gravity_mps2;
    const double exact = tr.com[0](1) + s.sim.initial_vz_mps * T - g * T * T / 2;
    err.push_back(tr.com.back()(1) - exact);
    CHECK(err.back() == doctest::Approx(-g * T * r.spec.sim.dt_s / 2).epsilon(1e-6));
  }
  for (size_t i = 0; i + 1 < err.size(); ++i) CHECK(err[i] / err[i + 1] == doctest::Approx(2.0).epsilon(1e-6));
}

// A jump with contact (the hold-extend guess: squat held, then an explosive
// extension and a take-off). The jump height's observed order from h, h/2,
// h/4 (with J = J* + C h^p + o(h^p)) must be near 1: a first-order scheme
// gives p -> 1 as h -> 0; at these h the o(h) terms (contact switches fall
// on the grid, the take-off step rounds to the grid) move it by a few tenths
// at most. The window 0.7 < p < 1.3 rejects a scheme that does not converge
// (p ~ 0: e.g. a re-simulation that ignores the finer step), one of the
// wrong order (p ~ 2), and differences that change sign (p = NaN).
TEST_CASE("a jump's height converges at first order in h") {
  RunSpec s = ResolveRunSpec({{"robot", "conventional"}});
  const std::vector<double> free =
      MakeInitialGuess(InitialGuess::kHoldExtend, s.sim.layout, s.sim.q_start, s.sim.q_final);
  const std::vector<Resimulation> study = StepSizeStudy(s, free, {1, 2, 4});
  REQUIRE(study.size() == 3);
  for (const Resimulation& r : study) {
    REQUIRE(r.ok);
    REQUIRE(r.summary.jumps == 1);
  }
  const double p = ObservedOrder(study[0].summary.performance, study[1].summary.performance,
                                 study[2].summary.performance);
  MESSAGE("heights " << study[0].summary.performance << " " << study[1].summary.performance << " "
                     << study[2].summary.performance << ", observed order " << p);
  CHECK(p > 0.7);
  CHECK(p < 1.3);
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
