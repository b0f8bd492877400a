// Run keys: defaults, validation, canonical form and key.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <set>

#include "engine/spec/run_spec.h"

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

// Run keys of model version 3 (the step-size contract, MODEL.md §7): a change
// of the canonical form, and so of every stored run's key, must be deliberate
// (a new model version, or a new key's default) and show here.
TEST_CASE("run keys are those of model version 3, bit for bit") {
  const std::vector<std::pair<const char*, const char*>> golden = {
    {R"({})", "cf10b11f95391cd1a76fdcb06ab9aeb6c5ff97000a61442d5f710a985ebad2ad"},
    {R"({"task":"broad"})", "309cb41808d964b72d10e2950293182a57091f0600eeb94a36d29f05cbfdb749"},
    {R"({"masses":"III","robot":"conventional"})", "aac699bad212e4727f890dd3d61b081a97220fc3e9108377a434324b262717f1"},
    {R"({"robot":"monoarticular","spring.activation_angle_deg":-120.5,"spring.geometry":"attachment","spring.law":"linear","spring.r_ankle":0.02,"spring.r_knee":0.04,"spring.stiffness":25000})", "cfe45e676cddcd2ff6f6db7b513ba7f2875c7e3e27aa574f7a998fe054574c19"},
    {R"({"dt":0.0025,"friction":0.8,"masses":{"calf":0.9,"foot":0.5,"thigh":1.0,"trunk":2.0},"q_final":[0.2,-0.3,-1.0],"q_start":[1.8,-2.0,0.8],"t_final":0.6})", "9f399dfc10af41dacb318d8595ffc1d4456d4478c0b80c764d982b647a379347"},
    {R"({"limits.body_clearance_m":0.01,"limits.jumps":-1,"limits.torque":25,"limits.velocity":18,"limits.velocity_on":"control_points"})", "6c34e81ae7716c4f73a91eb340b4b3295db8c70d5216fc287962d44183583c70"},
    {R"({"seed":7,"spline.clamp_end":5,"spline.clamp_start":4,"spline.free":4,"spline.free_points":[0.1,0.2,0.3,0.4,-0.1,-0.2,-0.3,-0.4,0.5,0.6,0.7,0.8],"starts":5})", "ec415e7bcbdc1e13285043ca56017c63a7f304a454ba0f8183d6b17f98fd53fb"},
    {R"({"weights.drift":7,"weights.height":8,"weights.performance":2,"weights.posture":5,"weights.rate":6,"weights.torque":3,"weights.velocity":4})", "f63ffc19685e41619869c744081c06d3e52badd4fff3dea18ea962253eda39a8"},
    {R"({"solver.continuation_stages":3,"solver.function_tolerance":1e-05,"solver.gradient_tolerance":1e-09,"solver.max_iterations":50,"solver.parameter_tolerance":1e-07})", "96c97f5ef53bf8426f01e9f0e0777d2fde38e1c7f12ed7f6643e91693fa60c32"},
    {R"({"search.evaluations":1000,"search.penalty":0,"search.polish":2,"search.popsize":16,"search.sigma0":0.3})", "1626491da3a2a6cd1305ede38c3707a8a41b99fa3db01952cb5b702c6d6081c6"},
  };
  for (const auto& [keys, key] : golden) {
    CAPTURE(keys);
    CHECK(RunKey(ResolveRunSpec(json::parse(keys))) == key);
  }
}

namespace {
// A valid value of `k` different from `v` (the key's default or a previous
// alternative), of the key's own type.
json OtherValue(const RunKeyDef& k, const json& v) {
  switch (k.type) {
    case KeyType::kNumber:
    case KeyType::kInteger: {
      // t_final must stay a multiple of dt.
      if (k.name == "dt") return 0.0025;
      if (k.name == "t_final") return 0.6;
      const double x = v.is_null() ? 0.5 : v.get<double>();
      // Inside [min, max]: step towards the larger room.
      const double up = std::isfinite(k.max) ? k.max - x : 1.0;
      const double down = x - k.min;
      double step = k.type == KeyType::kInteger ? 1.0 : 0.25 * std::min(std::abs(x) + 0.01, 1.0);
      if (up < step && down < step) step = 0.5 * std::max(up, down);
      const double y = up >= step ? x + step : x - step;
      return k.type == KeyType::kInteger ? json(static_cast<int>(y)) : json(y);
    }
    case KeyType::kChoice:
      for (const auto& c : k.choices) {
        if (c != v.get<std::string>()) return c;
      }
      return nullptr;
    case KeyType::kJoints: {
      json o = v;
      o[1] = o[1].get<double>() - 0.01;  // the knee, away from its upper limit 0
      return o;
    }
    case KeyType::kMasses:
      return v == json("paper") ? json("III") : json("paper");
    case KeyType::kFreePoints:
      return json(std::vector<double>(15, -0.5));  // 3 x spline.free (default 5)
    case KeyType::kDesign:
      return json{{"spring.stiffness", {1000.0, 30000.0}}};
    case KeyType::kScenarios:
      return json::array({"friction=0.4"});
  }
  return nullptr;
}
}  // namespace

TEST_CASE("every run key takes part in the run key, and round-trips") {
  const RunSpec base = ResolveRunSpec(json::object());
  const json canonical = CanonicalJson(base);
  std::set<std::string> seen = {RunKey(base)};
  for (const RunKeyDef& k : RunKeyDefs()) {
    CAPTURE(k.name);
    // The canonical JSON holds every key, and the default is the struct's own.
    // (a key off by default stays out of it while off: earlier keys are unchanged).
    REQUIRE(canonical.contains(k.name) != k.omit_when_default);
    const json current = k.omit_when_default ? k.default_value : canonical[k.name];
    if (!k.default_value.is_null()) CHECK(current == k.default_value);
    const json other = OtherValue(k, current);
    REQUIRE_FALSE(other.is_null());
    const RunSpec changed = ResolveRunSpec({{k.name, other}});
    CHECK(CanonicalJson(changed)[k.name] != current);
    CHECK(seen.insert(RunKey(changed)).second);  // a new key, for every run key
    // The canonical JSON reads back to the same run.
    CHECK(RunKey(ResolveRunSpec(CanonicalJson(changed))) == RunKey(changed));
  }
  CHECK(seen.size() == RunKeyDefs().size() + 1);
}

TEST_CASE("the key table is complete and documented") {
  std::set<std::string> names;
  for (const RunKeyDef& k : RunKeyDefs()) {
    CAPTURE(k.name);
    CHECK(names.insert(k.name).second);
    CHECK_FALSE(k.doc.empty());
    CHECK(k.get);
    CHECK(k.set);
    if (k.type == KeyType::kChoice) CHECK(k.choices.size() >= 2);
  }
  CHECK(RunKeysMarkdown().find("| `spring.stiffness` | number >= 0 | 10000.0 | N/m |") !=
        std::string::npos);
}
