// Run keys: defaults, validation, canonical form and key.
#include <doctest/doctest.h>

#include <chrono>

#include "engine/model/run_spec.h"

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

TEST_CASE("defaults follow MODEL.md §8 and the task sets t_final") {
  const RunSpec v = ResolveRunSpec(json::object());
  CHECK(v.sim.t_final_s == 0.5);
  CHECK(v.sim.NumSteps() == 100);
  CHECK(v.robot == Variant::kBiarticular);
  CHECK(v.spring.stiffness_N_per_m == 10000);
  const RunSpec b = ResolveRunSpec({{"task", "broad"}});
  CHECK(b.sim.t_final_s == 0.8);
}

TEST_CASE("bad values name the key and the problem") {
  CHECK(ErrorOf({{"spring.stifness", 1}}).find("did you mean 'spring.stiffness'") != std::string::npos);
  CHECK(ErrorOf({{"spring.stiffness", -1}}).find("spring.stiffness: out of range") != std::string::npos);
  CHECK(ErrorOf({{"spring.stiffness", "stiff"}}).find("must be a number") != std::string::npos);
  CHECK(ErrorOf({{"friction", -0.1}}).find("friction") != std::string::npos);
  CHECK(ErrorOf({{"t_final", 0.503}}).find("not a multiple of dt") != std::string::npos);
  CHECK(ErrorOf({{"q_start", {0, 0.5, 0}}}).find("knee angle") != std::string::npos);
  CHECK(ErrorOf({{"masses", {{"trunk", -1}, {"thigh", 1}, {"calf", 1}, {"foot", 1}}}}).find("masses.trunk") != std::string::npos);
  CHECK(ErrorOf({{"masses", "VI"}}).find("unknown mass set") != std::string::npos);
  CHECK(ErrorOf({{"robot", "triarticular"}}).find("must be one of") != std::string::npos);
  CHECK(ErrorOf({{"spline.free_points", {1, 2}}}).find("expected 3 x spline.free") != std::string::npos);
  CHECK(ErrorOf({{"spline.free", 2.5}}).find("integer") != std::string::npos);
  json k;
  CHECK_THROWS_AS(ApplySetArgument("friction=nan", &k), SpecError);
  CHECK_THROWS_AS(ApplySetArgument("noequals", &k), SpecError);
}

TEST_CASE("run key: equal specs hash equal, any change changes it") {
  const RunSpec a = ResolveRunSpec({{"robot", "biarticular"}});
  const RunSpec b = ResolveRunSpec({{"spring.stiffness", 10000.0}});  // the default, explicit
  CHECK(RunKey(a) == RunKey(b));
  CHECK(RunKey(a).size() == 64);
  const RunSpec c = ResolveRunSpec({{"spring.stiffness", 10001}});
  CHECK(RunKey(a) != RunKey(c));
  // Canonical JSON round-trips.
  CHECK(RunKey(ResolveRunSpec(CanonicalJson(c))) == RunKey(c));
}

TEST_CASE("-0 and 0 give one run key") {
  const RunSpec a = ResolveRunSpec({{"spring.r_knee", 0.0}, {"q_final", {0.175, -0.0, -1.047}}});
  const RunSpec b = ResolveRunSpec({{"spring.r_knee", -0.0}, {"q_final", {0.175, 0.0, -1.047}}});
  CHECK(RunKey(a) == RunKey(b));
  CHECK(CanonicalJson(b)["spring.r_knee"].dump() == "0.0");
  CHECK(CanonicalJson(a)["q_final"][1].dump() == "0.0");
}

TEST_CASE("a huge unknown key is cut in the message and costs no edit distance") {
  const std::string key(10'000'000, 'x');
  const auto t0 = std::chrono::steady_clock::now();
  const auto issues = CheckRunKeys({{key, 1}});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  REQUIRE(issues.size() == 1);
  CHECK(issues[0].key.size() < 100);
  CHECK(issues[0].message.find("10000000 characters") != std::string::npos);
  CHECK(s < 5.0);  // a guard against the quadratic edit distance (~20 s), not a benchmark
}
