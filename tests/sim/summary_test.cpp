// The motion summary's physical-jump rules (MODEL.md §7): flights are
// counted as jumps or unweighting, the lowest body point is tracked, and
// both rules are graded violations.
#include <doctest/doctest.h>

#include "engine/spec/run_motion.h"
#include "engine/sim/summary.h"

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
  any.jumps = -1;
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
  two.jumps = 2;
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
  lax.body_clearance_m = -0.05;
  tr.q[50](5) = 2.0;
  CHECK_FALSE(Mentions(Summarize(lax, lax.Model(), tr).feasibility, "below the ground"));
}
