// Co-design keys: validation, the run key, the mass normalization and the
// normalized search units.
#include <doctest/doctest.h>

#include "engine/spec/design.h"

using namespace jumpsweep;
using nlohmann::json;

namespace {
std::string ErrorOf(const json& keys) {
  try {
    ResolveRunSpec(keys);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("design bounds are checked, and name the key and the problem") {
  CHECK(ErrorOf({{"design", {{"friction", {0.4, 0.8}}}}}).find("design.friction: not a design key") !=
        std::string::npos);
  CHECK(ErrorOf({{"design", {{"spring.stiffness", {5000, 1000}}}}}).find("lo < hi") != std::string::npos);
  CHECK(ErrorOf({{"design", {{"spring.stiffness", {-1, 1000}}}}}).find("outside the key's range") !=
        std::string::npos);
  CHECK(ErrorOf({{"design", {{"spring.activation_angle_deg", {-200, -10}}}}}).find("outside") !=
        std::string::npos);
  CHECK(ErrorOf({{"design", {{"spring.stiffness", {1000}}}}}).find("[lo, hi]") != std::string::npos);
  CHECK(ErrorOf({{"robot", "conventional"}, {"design", {{"spring.stiffness", {1000, 2000}}}}})
            .find("has no spring") != std::string::npos);
  CHECK(ErrorOf({{"design", {{"masses", {0.2, 3}}}}, {"search.evaluations", 0}})
            .find("search.evaluations must be > 0") != std::string::npos);
  json k;
  CHECK_THROWS_AS(ApplyDesignArgument("spring.stiffness=1000", &k), SpecError);
  CHECK_THROWS_AS(ApplyDesignArgument("spring.stiffness=a:b", &k), SpecError);
  ApplyDesignArgument("spring.stiffness=1000:30000", &k);
  CHECK(k["design"]["spring.stiffness"] == json::array({1000, 30000}));
}

TEST_CASE("the run key covers the bounds; no design leaves earlier keys unchanged") {
  const RunSpec plain = ResolveRunSpec(json::object());
  CHECK_FALSE(CanonicalJson(plain).contains("design"));
  const RunSpec a = ResolveRunSpec({{"design", {{"spring.stiffness", {1000, 30000}}}}});
  const RunSpec b = ResolveRunSpec({{"design", {{"spring.stiffness", {1000, 30001}}}}});
  CHECK(RunKey(a) != RunKey(plain));
  CHECK(RunKey(a) != RunKey(b));
  CHECK(RunKey(ResolveRunSpec(CanonicalJson(a))) == RunKey(a));
}

TEST_CASE("designed specs: values clamp into the bounds, masses keep the total") {
  const RunSpec s = ResolveRunSpec({{"design",
                                     {{"spring.stiffness", {1000, 30000}},
                                      {"spring.activation_angle_deg", {-130, -50}},
                                      {"masses", {0.2, 3.0}}}}});
  const auto coords = DesignCoordinates(s);
  REQUIRE(coords.size() == 6);  // activation, stiffness (sorted keys), then 4 masses
  CHECK(coords[0].name == "masses.trunk");
  // The nominal design is the spec's own values: the paper's masses, -90 deg, 10000 N/m.
  const std::vector<double> nominal = NominalDesign(s);
  const RunSpec n = DesignedSpec(s, nominal);
  CHECK(n.design.empty());
  CHECK(n.masses.trunk_kg == doctest::Approx(2.031).epsilon(1e-12));
  CHECK(n.spring.stiffness_N_per_m == 10000);
  CHECK(n.spring.activation_angle_rad == doctest::Approx(-3.14159265358979323846 / 2));
  std::vector<double> v = nominal;
  v[0] = v[1] = v[2] = v[3] = 1.0;  // equal weights: equal masses, same total
  v[4] = -200;                      // clamped to -130
  v[5] = 1e6;                       // clamped to 30000
  const RunSpec d = DesignedSpec(s, v);
  const double total = 2.031 + 1.033 + 0.963 + 0.399;
  CHECK(d.masses.trunk_kg == doctest::Approx(total / 4));
  CHECK(d.masses.foot_kg == doctest::Approx(total / 4));
  CHECK(d.Model().TotalMass() == doctest::Approx(total));
  CHECK(d.activation_angle_deg == -130);
  CHECK(d.spring.stiffness_N_per_m == 30000);
  const auto values = DesignValues(s, d);
  CHECK(values[5].first == "spring.stiffness");
  CHECK(values[5].second == 30000);
  for (const DesignCoordinate& c : coords) {
    CHECK(FromSearchUnits(c, ToSearchUnits(c, 0.5 * (c.lo + c.hi))) == doctest::Approx(0.5 * (c.lo + c.hi)));
    CHECK(FromSearchUnits(c, -1.0) == c.lo);
    CHECK(FromSearchUnits(c, 100.0) == c.hi);
  }
}

TEST_CASE("a donor's design, clamped into the run's bounds, is where its winner is replayed") {
  const RunSpec s = ResolveRunSpec({{"design",
                                     {{"spring.stiffness", {1000, 20000}},
                                      {"spring.activation_angle_deg", {-120, -60}}}}});
  const RunSpec inside = ResolveRunSpec({{"spring.stiffness", 5000}, {"spring.activation_angle_deg", -100}});
  const RunSpec outside = ResolveRunSpec({{"spring.stiffness", 50000}, {"spring.activation_angle_deg", -10}});
  CHECK(DesignOfDonor(s, inside) == std::vector<double>{-100, 5000});
  CHECK(DesignOfDonor(s, outside) == std::vector<double>{-60, 20000});
  const RunSpec d = DesignedSpec(s, DesignOfDonor(s, inside));
  CHECK(RunKey(d) == RunKey(inside));  // exactly the donor's own run
}

TEST_CASE("a donor's masses outside the weight bounds are still replayed exactly") {
  const RunSpec s = ResolveRunSpec({{"design", {{"masses", {0.2, 3.0}}}}});
  // A co-design winner's realized masses (trunk 3.69 kg > 3.0, from weights
  // in [0.2, 3.0]): the replay weights are a scale of them, not a clamp.
  const RunSpec winner = DesignedSpec(s, {3.0, 0.2, 0.2, 0.2});
  REQUIRE(winner.masses.trunk_kg > 3.0);
  const RunSpec replay = DesignedSpec(s, DesignOfDonor(s, winner));
  CHECK(replay.masses.trunk_kg == doctest::Approx(winner.masses.trunk_kg).epsilon(1e-12));
  CHECK(replay.masses.thigh_kg == doctest::Approx(winner.masses.thigh_kg).epsilon(1e-12));
  CHECK(replay.masses.calf_kg == doctest::Approx(winner.masses.calf_kg).epsilon(1e-12));
  CHECK(replay.masses.foot_kg == doctest::Approx(winner.masses.foot_kg).epsilon(1e-12));
  for (double w : DesignOfDonor(s, winner)) {
    CHECK(w >= 0.2);
    CHECK(w <= 3.0);
  }
}

TEST_CASE("stored (realized) design values reproduce the designed run exactly") {
  const RunSpec s = ResolveRunSpec({{"design", {{"masses", {0.2, 3.0}}, {"spring.stiffness", {0, 50000}}}}});
  // Weights whose normalized trunk mass leaves [0.2, 3.0]: the realized
  // values are stored, and must give back the same model bit for bit.
  const RunSpec d = DesignedSpec(s, {3.0, 0.2, 0.2, 0.2, 25000});
  CHECK(d.masses.trunk_kg > 3.0);
  const RunSpec again = ApplyDesignValues(s, DesignValues(s, d));
  CHECK(RunKey(again) == RunKey(d));
  CHECK(again.Model().TotalMass() == d.Model().TotalMass());
}

TEST_CASE("a stored design is applied only when it gives a number for each coordinate") {
  const RunSpec s = ResolveRunSpec({{"design", {{"spring.stiffness", {1000, 30000}}, {"leg.foot_length", {0.16, 0.26}}}}});
  const auto d = SpecAtStoredDesign(s, {{"spring.stiffness", 2500.0}, {"leg.foot_length", 0.24}});
  REQUIRE(d);
  CHECK(d->design.empty());
  CHECK(d->spring.stiffness_N_per_m == 2500.0);
  CHECK(d->leg.heel_m + d->leg.toe_m == doctest::Approx(0.24));
  CHECK_FALSE(SpecAtStoredDesign(s, {{"spring.stiffness", 2500.0}}));                                  // one missing
  CHECK_FALSE(SpecAtStoredDesign(s, {{"spring.stiffness", 2500.0}, {"leg.foot_length", "x"}}));         // not a number
  CHECK_FALSE(SpecAtStoredDesign(s, {{"spring.stiffness", 1.0}, {"leg.foot_length", 0.2}, {"masses.trunk", 2.0}}));
  CHECK_FALSE(SpecAtStoredDesign(s, json::array()));                                                   // not an object
  CHECK_FALSE(SpecAtStoredDesign(s, json(nullptr)));
}

TEST_CASE("a design coordinate's unit: its run key's, kg for a mass, none for a ratio") {
  CHECK(DesignUnit("spring.stiffness") == "N/m");
  CHECK(DesignUnit("spring.activation_angle_deg") == "deg");
  CHECK(DesignUnit("spring.r_knee") == "m");
  CHECK(DesignUnit("leg.calf") == "m");
  CHECK(DesignUnit("masses.trunk") == "kg");
  CHECK(DesignUnit("leg.foot_length") == "m");
  CHECK(DesignUnit("leg.thigh_fraction").empty());
  for (const std::string& name : DesignKeyNames()) {
    CAPTURE(name);
    if (name != "masses" && name != "leg.thigh_fraction") CHECK_FALSE(DesignUnit(name).empty());
  }
}
