// The leg as run keys (leg.*): Table I's values change nothing, a scaled leg
// follows the scaling law of statics, and the physics invariants and the
// exact Jacobian hold on legs other than the paper's.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/pipeline/optimize.h"
#include "engine/spec/design.h"
#include "engine/spec/motion_judge.h"
#include "engine/search/initial_guess.h"
#include "engine/sim/summary.h"
#include "engine/spec/run_motion.h"

#include "tests/hold_motion.h"

using namespace jumpsweep;
using nlohmann::json;

namespace {

std::vector<double> Hold(RunSpec* s) { return testing::HoldMotion(s); }

// Two legs unlike the paper's: short thighs on long calves with rod
// inertias; a long foot reaching far behind the ankle under a short trunk.
const json kLegA = {{"robot", "biarticular"}, {"leg.thigh", 0.21}, {"leg.calf", 0.30},
                    {"leg.inertia", "rod"}, {"leg.start", "stable-squat"}};
const json kLegB = {{"robot", "monoarticular"}, {"leg.trunk", 0.30}, {"leg.heel", 0.12},
                    {"leg.toe", 0.10}, {"leg.ankle_height", 0.07}, {"leg.start", "stable-squat"}};

}  // namespace

TEST_CASE("Table I's leg given key by key is the default run, to the bit") {
  const json table1 = {{"leg.trunk", 0.370}, {"leg.thigh", 0.254}, {"leg.calf", 0.255},
                       {"leg.ankle_height", 0.0935}, {"leg.heel", 0.100}, {"leg.toe", 0.100},
                       {"leg.spring_offset", 0.030}, {"leg.inertia", "paper"}, {"leg.start", "given"}};
  const RunSpec given = ResolveRunSpec(table1), plain = ResolveRunSpec(json::object());
  CHECK(RunKey(given) == RunKey(plain));
  CHECK(CanonicalJson(plain).dump().find("leg.") == std::string::npos);
  const auto x = MakeInitialGuess(InitialGuess::kHoldExtend, plain.sim.layout, plain.sim.q_start,
                                  plain.sim.q_final);
  const auto a = SimulateMotion(given, x), b = SimulateMotion(plain, x);
  REQUIRE(a.ok);
  for (int k = 0; k <= a.num_steps; ++k) {
    CHECK(a.q[k] == b.q[k]);
    if (k < a.num_steps) CHECK(a.tau[k] == b.tau[k]);
  }
}

TEST_CASE("a leg scaled by s with masses s^3: static contact forces scale by s^3, torques by s^4") {
  // Statics of the squat: the normal forces carry the weight, M g (s^3),
  // split between heel and toe by the COM's place along the foot (all lengths
  // s, so the same split); each joint torque is a weight times a lever arm
  // (s^3 s). With Table I's inertia rule the inertias scale by s^5 and play
  // no part at rest.
  const double s = 1.2, s3 = s * s * s;
  const json masses = {{"trunk", 2.031}, {"thigh", 1.033}, {"calf", 0.963}, {"foot", 0.399}};
  json big_masses;
  for (const auto& [k, v] : masses.items()) big_masses[k] = v.get<double>() * s3;
  RunSpec base = ResolveRunSpec({{"robot", "conventional"}, {"masses", masses}});
  RunSpec big = ResolveRunSpec({{"robot", "conventional"}, {"masses", big_masses},
                                {"leg.trunk", 0.370 * s}, {"leg.thigh", 0.254 * s}, {"leg.calf", 0.255 * s},
                                {"leg.ankle_height", 0.0935 * s}, {"leg.heel", 0.100 * s},
                                {"leg.toe", 0.100 * s}});
  const auto ta = SimulateMotion(base, Hold(&base)), tb = SimulateMotion(big, Hold(&big));
  REQUIRE(ta.ok);
  REQUIRE(tb.ok);
  const double h = base.sim.dt_s;
  const double weight = base.Model().TotalMass() * 9.81;
  // (The contact solve's regularization, 1e-6 of the Delassus trace, leaves ~2e-6 of the weight.)
  CHECK((ta.impulse[0](0) + ta.impulse[0](2)) / h == doctest::Approx(weight).epsilon(1e-5));
  for (int c : {0, 2}) {  // heel and toe normal forces
    CHECK(tb.impulse[0](c) / h == doctest::Approx(s3 * ta.impulse[0](c) / h).epsilon(1e-6));
  }
  for (int j = 0; j < 3; ++j) {
    CHECK(tb.tau[0](j) == doctest::Approx(s3 * s * ta.tau[0](j)).epsilon(1e-6));
  }
  // And the legs stand: the squat holds still.
  CHECK((tb.q.back().head<3>() - tb.q.front().head<3>()).norm() < 1e-6);
}

TEST_CASE("physics invariants on two non-default legs: statics, and momentum in flight") {
  for (const json& leg : {kLegA, kLegB}) {
    CAPTURE(leg.dump());
    // Statics: the squat holds, the normal forces carry the weight, no net friction.
    RunSpec s = ResolveRunSpec(leg);
    const auto tr = SimulateMotion(s, Hold(&s));
    REQUIRE(tr.ok);
    const double h = s.sim.dt_s, weight = s.Model().TotalMass() * 9.81;
    for (int k = 0; k < tr.num_steps; k += 20) {
      CHECK((tr.impulse[k](0) + tr.impulse[k](2)) / h == doctest::Approx(weight).epsilon(1e-5));
      CHECK(tr.impulse[k](0) > 0);  // the stable squat stands on both heel and toe
      CHECK(tr.impulse[k](2) > 0);
      CHECK(std::abs(tr.impulse[k](1) + tr.impulse[k](3)) / h < 1e-3);
    }
    CHECK((tr.q.back().head<3>() - tr.q.front().head<3>()).norm() < 1e-6);
    // Flight: thrown clear of the ground, the angular momentum about the COM
    // is conserved to rounding and the COM falls at g.
    RunSpec f = ResolveRunSpec(leg);
    f.sim.initial_lift_m = 2.0;
    f.sim.initial_vz_mps = 3.0;
    const auto fl = SimulateMotion(f, MakeInitialGuess(InitialGuess::kLinear, f.sim.layout, f.sim.q_start,
                                                       f.sim.q_final));
    REQUIRE(fl.ok);
    double drift = 0, sum_acc = 0;
    for (int k = 0; k <= fl.num_steps; ++k) {
      REQUIRE(fl.gap[k].minCoeff() > 0.1);
      drift = std::max(drift, std::abs(fl.angmom[k] - fl.angmom[0]));
    }
    for (int k = 0; k < fl.num_steps; ++k) sum_acc += (fl.com_vel[k + 1](1) - fl.com_vel[k](1)) / h + 9.81;
    CHECK(drift < 1e-12);
    CHECK(std::abs(sum_acc / fl.num_steps) < 1e-3);
  }
}

TEST_CASE("the exact Jacobian matches central differences on a non-default leg") {
  for (const json& leg : {kLegA, kLegB}) {
    CAPTURE(leg.dump());
    const RunSpec spec = ResolveRunSpec(leg);
    const auto x = MakeStart(4, 99, 0.1, spec.sim.layout, spec.sim.q_start, spec.sim.q_final);
    const GradientCheck g = CheckGradient(spec, x, 1e-6);
    MESSAGE("max relative error " << g.max_relative_error << ", " << g.switch_parameters.size()
                                  << " parameter(s) at switches");
    CHECK(g.switch_parameters.size() <= 5);
    CHECK(g.max_relative_error < 1e-4);  // the threshold of the paper leg's check (optimizer_test)
  }
}

TEST_CASE("the stable squat puts the COM where Table I's squat has it along the foot; an unstable start is refused") {
  // Table I's squat stands on heel and toe with 5.70 and 37.72 N (MODEL.md §4,
  // simulate_test): the COM is 37.72 / 43.42 = 86.9 % of the way from heel to toe.
  CHECK(SquatFootFraction() == doctest::Approx(37.72 / (5.70 + 37.72)).epsilon(0.002));
  const RunSpec paper = ResolveRunSpec({{"leg.start", "stable-squat"}});
  CHECK(paper.sim.q_start[0] == doctest::Approx(1.919).epsilon(1e-12));  // it derives the given squat back
  for (const json& leg : {kLegA, kLegB}) {
    const RunSpec s = ResolveRunSpec(leg);
    const RobotModel m = s.Model();
    CHECK(FlatFootComOffset(m, s.sim.q_start) ==
          doctest::Approx(-m.heel_m + SquatFootFraction() * (m.heel_m + m.toe_m)).epsilon(1e-12));
    // Knee and ankle as given; the canonical keys hold the derived hip and resolve to the same run.
    CHECK(s.sim.q_start[1] == ResolveRunSpec(json::object()).sim.q_start[1]);
    CHECK(RunKey(ResolveRunSpec(CanonicalJson(s))) == RunKey(s));
  }
  json unstable = kLegB;
  unstable.erase("leg.start");
  unstable["leg.toe"] = 0.02;
  try {
    ResolveRunSpec(unstable);
    FAIL("an unstable start posture was accepted");
  } catch (const SpecError& e) {
    CHECK(std::string(e.what()).find("q_start: the start posture is not statically stable") != std::string::npos);
  }
  CHECK_THROWS_AS(ResolveRunSpec({{"leg.thigh", -0.2}}), SpecError);
  CHECK_THROWS_AS(ResolveRunSpec({{"leg.toe", 0.0}}), SpecError);
}

TEST_CASE("leg design coordinates: the thigh fraction keeps thigh + calf, the foot length heel : toe") {
  const RunSpec s = ResolveRunSpec({{"robot", "conventional"}, {"leg.heel", 0.08}, {"leg.toe", 0.12},
                                    {"design", {{"leg.thigh_fraction", {0.40, 0.52}},
                                                {"leg.foot_length", {0.16, 0.24}}}}});
  const auto coords = DesignCoordinates(s);
  REQUIRE(coords.size() == 2);
  const std::vector<double> nominal = NominalDesign(s);  // the spec's own leg, clamped into the bounds
  CHECK(nominal[0] == doctest::Approx(0.20));  // foot_length (keys sorted): 0.08 + 0.12
  CHECK(nominal[1] == doctest::Approx(0.254 / 0.509));
  const RunSpec d = DesignedSpec(s, {0.22, 0.45});
  CHECK(d.leg.thigh_m + d.leg.calf_m == doctest::Approx(0.509).epsilon(1e-12));
  CHECK(d.leg.thigh_m == doctest::Approx(0.45 * 0.509).epsilon(1e-12));
  CHECK(d.leg.heel_m + d.leg.toe_m == doctest::Approx(0.22).epsilon(1e-12));
  CHECK(d.leg.heel_m / d.leg.toe_m == doctest::Approx(0.08 / 0.12).epsilon(1e-12));
  const auto values = DesignValues(s, d);
  CHECK(RunKey(ApplyDesignValues(s, values)) == RunKey(d));
  // Bounds and combinations are checked, naming the key.
  const auto error = [](const json& keys) {
    try {
      ResolveRunSpec(keys);
    } catch (const SpecError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(error({{"design", {{"leg.thigh_fraction", {0.3, 1.2}}}}}).find("design.leg.thigh_fraction") != std::string::npos);
  CHECK(error({{"design", {{"leg.thigh_fraction", {0.4, 0.5}}, {"leg.thigh", {0.2, 0.3}}}}}).find("one or the other") !=
        std::string::npos);
  CHECK(error({{"leg.start", "stable-squat"}, {"design", {{"leg.foot_length", {0.16, 0.24}}}}}).find("leg.start = given") !=
        std::string::npos);
  CHECK(error({{"robot", "conventional"}, {"design", {{"leg.calf", {0.2, 0.3}}}}}).empty());  // no spring needed
}

TEST_CASE("a designed leg whose start posture does not stand is infeasible; a co-design run over the leg stays in its bounds") {
  // The paper's squat has its COM 0.074 m ahead of the ankle: on a foot whose
  // toe is 0.05 m ahead (foot length 0.10 at heel = toe), it does not stand.
  const RunSpec s = ResolveRunSpec({{"robot", "conventional"}, {"design", {{"leg.foot_length", {0.10, 0.26}}}},
                                    {"search.evaluations", 600}, {"starts", 1}, {"search.polish", 1},
                                    {"solver.max_iterations", 5}});
  const RunSpec short_foot = DesignedSpec(s, {0.10});
  const auto x = MakeInitialGuess(InitialGuess::kHoldExtend, s.sim.layout, s.sim.q_start, s.sim.q_final);
  const MotionVerdict v = MotionJudge(short_foot).Judge(x);
  CHECK_FALSE(v.feasible);
  bool named = false;
  for (const auto& why : v.violations) named |= why.find("the start posture does not stand") != std::string::npos;
  CHECK(named);
  const RunResult r = Optimize(s);
  REQUIRE(r.design.size() == 1);
  CHECK(r.design[0].first == "leg.foot_length");
  CHECK(r.design[0].second >= 0.10);
  CHECK(r.design[0].second <= 0.26);
  if (r.status == RunStatus::kOk) {  // the winner is feasible on its own leg
    const RunSpec won = ApplyDesignValues(s, r.design);
    CHECK(MotionJudge(won, FinalLadder()).Judge(r.free_points).feasible);
  }
}

TEST_CASE("per-link COM and inertia keys: the defaults to the bit, and a moved trunk COM by hand") {
  const RunSpec plain = ResolveRunSpec(json::object());
  const RobotModel m0 = plain.Model();
  json explicit_keys = {{"leg.com_foot", 0.5}, {"leg.com_calf", 0.5}, {"leg.com_thigh", 0.5}, {"leg.com_trunk", 0.5}};
  const char* inertia[4] = {"leg.inertia_foot", "leg.inertia_calf", "leg.inertia_thigh", "leg.inertia_trunk"};
  for (int l = 0; l < kNumLinks; ++l) explicit_keys[inertia[l]] = m0.inertia_kgm2[l];  // the rule's own values
  const RunSpec given = ResolveRunSpec(explicit_keys);
  const RobotModel m1 = given.Model();
  for (int l = 0; l < kNumLinks; ++l) {
    CHECK(m1.inertia_kgm2[l] == m0.inertia_kgm2[l]);
    CHECK(m1.com_local_m[l] == m0.com_local_m[l]);
  }
  const auto x = MakeInitialGuess(InitialGuess::kHoldExtend, plain.sim.layout, plain.sim.q_start, plain.sim.q_final);
  const auto a = SimulateMotion(given, x), b = SimulateMotion(plain, x);
  for (int k = 0; k <= a.num_steps; ++k) CHECK(a.q[k] == b.q[k]);
  // The trunk's COM at 0.6 of its length instead of 0.5: standing straight,
  // the whole COM rises by m_trunk a 0.1 / M, and J_perf's reference with it.
  const RunSpec moved = ResolveRunSpec({{"leg.com_trunk", 0.6}, {"leg.inertia_trunk", 0.03}});
  const RobotModel m2 = moved.Model();
  CHECK(m2.com_local_m[kTrunk][1] == doctest::Approx(0.6 * 0.370));
  CHECK(m2.inertia_kgm2[kTrunk] == 0.03);
  const double rise = m0.mass_kg[kTrunk] * 0.370 * 0.1 / m0.TotalMass();
  const auto tr = SimulateMotion(moved, x);
  REQUIRE(tr.ok);
  CHECK(Summarize(moved, m2, tr).standing_com_height_m ==
        doctest::Approx(Summarize(plain, m0, b).standing_com_height_m + rise).epsilon(1e-12));
  CHECK_THROWS_AS(ResolveRunSpec({{"leg.com_calf", 1.5}}), SpecError);
  CHECK_THROWS_AS(ResolveRunSpec({{"leg.inertia_foot", -1}}), SpecError);
}
