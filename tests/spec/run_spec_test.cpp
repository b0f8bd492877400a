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

// Run keys of model version 5 (the final ladder h .. h/64, the search's
// touchdown and drift margins, the departure state not an approach,
// MODEL.md §7-§8): a change
// of the canonical form, and so of every stored run's key, must be deliberate
// (a new model version, or a new key's default) and show here.
// Every key changed on 2026-12-24 with the scouts (search.scout, always in
// the key, and search.evaluations 16000; a broad jump 0 and 40000), and
// again with the rounds (search.rounds 4, always in the key; a broad jump
// 1), and a broad jump's on 2026-12-25 with its one large descent
// (search.evaluations 200000, search.popsize 768,
// search.tol_fun_generations 50): a run of the old default search is not a
// run of the new one. Every key changed again with model version 5 and
// search.walk (2026-12-25).
TEST_CASE("run keys are those of model version 5 with the scouts, four rounds and the ridge walk, bit for bit") {
  const std::vector<std::pair<const char*, const char*>> golden = {
    {R"({})", "53364fe760fd464d8aba1cdde10b0bc8b03f9285ef258908ac62069eb4fe7456"},
    {R"({"task":"broad"})", "1f922aad3d41cb5c619c673c39eb845c24867e59e898604d21fafd2880569c89"},
    {R"({"masses":"III","robot":"conventional"})", "220037966f65702fa6bda4e2113f89cb9155c6c85ffc94e795607c021ba7f996"},
    {R"({"robot":"monoarticular","spring.activation_angle_deg":-120.5,"spring.geometry":"attachment","spring.law":"linear","spring.r_ankle":0.02,"spring.r_knee":0.04,"spring.stiffness":25000})", "cdc81561a5fcaae6864ddf86dee42f49efd30289171c1ffceba9124848837990"},
    {R"({"dt":0.0025,"friction":0.8,"masses":{"calf":0.9,"foot":0.5,"thigh":1.0,"trunk":2.0},"q_final":[0.2,-0.3,-1.0],"q_start":[1.8,-2.0,0.8],"t_final":0.6})", "98eb525d285d6ae05f1138655b8a0a9860ccd73acac74312fd2e5399d37ced7d"},
    {R"({"limits.body_clearance_m":0.01,"limits.jumps":-1,"limits.torque":25,"limits.velocity":18,"limits.velocity_on":"control_points"})", "c6d3e543724a20f862bcb2495a3605c93ff72989f9123ab4288cbf73eb8d44ed"},
    {R"({"seed":7,"spline.clamp_end":5,"spline.clamp_start":4,"spline.free":4,"spline.free_points":[0.1,0.2,0.3,0.4,-0.1,-0.2,-0.3,-0.4,0.5,0.6,0.7,0.8],"starts":5})", "c878d60ea6f8980fc37d231b63708f4e649865a681b1a7b8c9bd2e3af5bf4abc"},
    {R"({"weights.drift":7,"weights.height":8,"weights.performance":2,"weights.posture":5,"weights.rate":6,"weights.torque":3,"weights.velocity":4})", "0a46407c44d64d34e3463b370fc8af7089a9cec4a11244c566f4aa0e356d5ece"},
    {R"({"solver.continuation_stages":3,"solver.function_tolerance":1e-05,"solver.gradient_tolerance":1e-09,"solver.max_iterations":50,"solver.parameter_tolerance":1e-07})", "4d832f938d9edefc0e01db50978199da8d261e7ebf5a8257df11552a377ca4ec"},
    {R"({"search.evaluations":1000,"search.penalty":0,"search.polish":2,"search.popsize":16,"search.sigma0":0.3})", "41abeb9db683553128a3a6531fc45e8073b9b64d262f7715d54a667ba5b8dafa"},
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
      // A leg value 2 % larger (an inertia of 0, "by the rule", becomes
      // 1e-3 kg m^2): the default squat stays over the foot.
      if (k.name.rfind("leg.", 0) == 0) return v.get<double>() == 0 ? 1e-3 : v.get<double>() * 1.02;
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
    case KeyType::kPerJoint: {  // one joint changed: the array form
      const double x = v.get<double>();
      return json::array({x + 0.25 * (std::abs(x) + 0.01), x, x});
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
  CHECK(RunKeysMarkdown().find("| `spring.stiffness` | cell | number >= 0 | 10000.0 | N/m |") !=
        std::string::npos);
}

TEST_CASE("key roles: what a motion shares, what sets a cell apart, how it is searched") {
  const auto role = [](const std::string& name) {
    const RunKeyDef* k = FindRunKey(name);
    REQUIRE(k != nullptr);
    return k->role;
  };
  for (const char* k : {"task", "masses", "t_final", "dt", "friction", "q_start", "q_final",
                        "leg.trunk", "leg.start", "limits.torque", "limits.motor", "limits.velocity",
                        "motor.rotor_inertia", "limits.touchdown_speed", "spline.free"}) {
    CAPTURE(k);
    CHECK(role(k) == KeyRole::kMotion);
  }
  for (const char* k : {"robot", "spring.stiffness", "spring.activation_angle_deg", "spring.geometry",
                        "spring.law", "spring.r_knee", "spring.r_ankle", "design", "robust"}) {
    CAPTURE(k);
    CHECK(role(k) == KeyRole::kCell);
  }
  for (const char* k : {"starts", "spline.free_points", "search.evaluations", "search.verify",
                        "solver.max_iterations", "weights.posture"}) {
    CAPTURE(k);
    CHECK(role(k) == KeyRole::kSearch);
  }
  CHECK(role("seed") == KeyRole::kSeed);
  for (const json& k : RunKeysJson()) {
    CAPTURE(k.dump());
    CHECK(std::string(KeyRoleName(FindRunKey(k["name"])->role)) == k["role"].get<std::string>());
  }
}

TEST_CASE("a broad jump runs two descents of population 384 without the scouts unless its search is given") {
  const RunSpec vertical = ResolveRunSpec(json::object());
  CHECK(vertical.search.scout == 9);
  CHECK(vertical.search.evaluations == 16000);
  CHECK(vertical.search.popsize == 24);
  CHECK(vertical.search.tol_fun_generations == 0);
  const RunSpec broad = ResolveRunSpec({{"task", "broad"}});
  CHECK(broad.search.scout == 0);
  CHECK(broad.search.evaluations == kBroadEvaluations);
  CHECK(broad.search.popsize == kBroadPopsize);
  CHECK(broad.search.tol_fun_generations == kBroadTolFunGenerations);
  CHECK(broad.search.restart_budget == kBroadRestartEvaluations);
  CHECK(broad.search.population_growth == 1);
  // Each of the package's keys can be given on its own.
  const RunSpec one = ResolveRunSpec({{"task", "broad"}, {"search.restart_budget", 0}});
  CHECK(one.search.restart_budget == 0);
  CHECK(one.search.popsize == kBroadPopsize);
  CHECK(one.search.population_growth == 1);
  const RunSpec growing = ResolveRunSpec({{"task", "broad"}, {"search.population_growth", 2}});
  CHECK(growing.search.population_growth == 2);
  CHECK(growing.search.restart_budget == kBroadRestartEvaluations);
  // A budget or a population given replaces the package by the general
  // defaults (population 24 and Hansen's window; 16000 evaluations), as a
  // test's tiny budget needs.
  const RunSpec budget = ResolveRunSpec({{"task", "broad"}, {"search.evaluations", 500}});
  CHECK(budget.search.scout == 0);
  CHECK(budget.search.evaluations == 500);
  CHECK(budget.search.popsize == 24);
  CHECK(budget.search.tol_fun_generations == 0);
  CHECK(budget.search.restart_budget == 0);
  CHECK(budget.search.population_growth == 2);
  const RunSpec population = ResolveRunSpec({{"task", "broad"}, {"search.popsize", 48}});
  CHECK(population.search.evaluations == 16000);
  CHECK(population.search.tol_fun_generations == 0);
  CHECK(population.search.popsize == 48);
  const RunSpec window = ResolveRunSpec({{"task", "broad"}, {"search.tol_fun_generations", 20}});
  CHECK(window.search.popsize == kBroadPopsize);
  CHECK(window.search.tol_fun_generations == 20);
  const RunSpec scouted = ResolveRunSpec({{"task", "broad"}, {"search.scout", 9}});
  CHECK(scouted.search.scout == 9);
  CHECK(scouted.search.evaluations == 16000);
  // The key says what ran.
  CHECK(CanonicalJson(broad).at("search.scout") == 0);
  CHECK(CanonicalJson(broad).at("search.evaluations") == kBroadEvaluations);
  CHECK(CanonicalJson(broad).at("search.popsize") == kBroadPopsize);
  CHECK(CanonicalJson(broad).at("search.tol_fun_generations") == kBroadTolFunGenerations);
  CHECK(CanonicalJson(broad).at("search.restart_budget") == kBroadRestartEvaluations);
  CHECK(CanonicalJson(broad).at("search.population_growth") == 1);
}
