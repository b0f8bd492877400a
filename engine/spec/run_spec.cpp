#include "engine/spec/run_spec.h"
#include "engine/spec/run_key_hash.h"
#include "engine/spec/robust.h"

#include <openssl/evp.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace jumpsweep {
namespace {

using nlohmann::json;
// -0 and 0 are one value: numbers equal to zero are written as 0.0, so that
// they give one run key.
void CanonicalZeros(json* j) {
  if (j->is_number_float() && j->get<double>() == 0.0) {
    *j = 0.0;
  } else if (j->is_array() || j->is_object()) {
    for (auto& x : *j) CanonicalZeros(&x);
  }
}

}  // namespace

double SquatFootFraction() {
  static const double p = [] {
    const RobotModel m = MakeRobotModel(MassSet{}, Variant::kConventional, SpringParams{});
    return (FlatFootComOffset(m, SimSettings{}.q_start) + m.heel_m) / (m.heel_m + m.toe_m);
  }();
  return p;
}

namespace {

// leg.start = stable-squat: q_start's hip angle replaced by the one that puts
// the COM where Table I's squat has it along the foot, a fraction
// SquatFootFraction() of the way from heel to toe. Then the start posture
// must be statically stable on both contacts: with the foot flat, the COM
// strictly between heel and toe (MODEL.md §1).
void CheckStartPosture(RunSpec* s, std::vector<SpecIssue>* issues) {
  const RobotModel m = s->Model();
  const double target = -m.heel_m + SquatFootFraction() * (m.heel_m + m.toe_m);
  if (s->stable_squat) {
    // Only the trunk turns with the hip: x(q_hip) = rest - (m_trunk a/2 / M) sin(a_thigh - q_hip).
    std::array<double, 3> q = s->sim.q_start;
    q[0] = 0.0;
    const double a_thigh = -q[2] - q[1];
    const double lever = m.mass_kg[kTrunk] * m.com_local_m[kTrunk][1] / m.TotalMass();
    const double rest = FlatFootComOffset(m, q) + lever * std::sin(a_thigh);
    const double v = (rest - target) / lever;
    if (!(std::abs(v) <= 1.0)) {
      std::ostringstream os;
      os << "stable-squat: no hip angle puts the COM at its place along the foot with q_start's knee "
            "and ankle ("
         << s->sim.q_start[1] << ", " << s->sim.q_start[2] << " rad): give another q_start";
      issues->push_back({"leg.start", os.str()});
      return;
    }
    s->sim.q_start[0] = a_thigh - std::asin(v);
  }
  const double x = FlatFootComOffset(m, s->sim.q_start);
  if (!OverFoot(m, x)) {
    std::ostringstream os;
    os << "the start posture is not statically stable on this leg: its COM is " << x
       << " m from the ankle, outside the foot (heel at " << 0.0 - m.heel_m << " m, toe at " << m.toe_m
       << " m); give a q_start over the foot, or leg.start = stable-squat to derive the hip angle";
    issues->push_back({"q_start", os.str()});
  }
}

}  // namespace

RunSpec ResolveRunSpec(const json& given) {
  std::vector<SpecIssue> issues = CheckRunKeys(given);
  if (!issues.empty()) throw SpecError(issues);
  // Every key in table order: the given value, else the default.
  RunSpec s;
  for (const RunKeyDef& k : RunKeyDefs()) {
    const auto it = given.find(k.name);
    k.set(it != given.end() ? *it : k.default_value, &s);
  }
  // The broad jump has no scouts unless search.scout is given: the scouts'
  // squat-first starts, raced on their early values, lose its tall descents,
  // which squat late (reports/search-quality.md, "The scouts"). Unless its
  // budget or population is given, it runs two descents of population 384
  // (from hold-extend, then from sequenced; search_settings.h): IPOP from
  // population 24 ends in shallow basins, and a descent of 384 climbs to
  // the forward jump's family.
  if (s.task == Task::kBroad && !given.contains("search.scout")) {
    s.search.scout = 0;
    if (!given.contains("search.evaluations") && !given.contains("search.popsize")) {
      s.search.evaluations = kBroadEvaluations;
      s.search.popsize = kBroadPopsize;
      if (!given.contains("search.restart_budget")) s.search.restart_budget = kBroadRestartEvaluations;
      if (!given.contains("search.population_growth")) s.search.population_growth = 1;
      if (!given.contains("search.tol_fun_generations")) {
        s.search.tol_fun_generations = kBroadTolFunGenerations;
      }
    }
  }
  // It keeps one round unless search.rounds is given: its round takes
  // 2-3 minutes, and four rounds would cost 4 x.
  if (s.task == Task::kBroad && !given.contains("search.rounds")) s.search.rounds = 1;

  // Checks across keys.
  const double ratio = s.sim.t_final_s / s.sim.dt_s;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    std::ostringstream os;
    os << "t_final = " << s.sim.t_final_s << " s is not a multiple of dt = " << s.sim.dt_s
       << " s (t_final / dt = " << ratio << ")";
    issues.push_back({"t_final", os.str()});
  } else if (std::round(ratio) > 100000) {
    issues.push_back({"dt", "more than 100000 steps"});
  }
  if (s.free_points) {
    const std::vector<double>& fp = *s.free_points;
    const size_t want = 3 * static_cast<size_t>(s.sim.layout.num_free);
    if (fp.size() != want) {
      issues.push_back({"spline.free_points", "has " + std::to_string(fp.size()) +
                                                  " values, expected 3 x spline.free = " +
                                                  std::to_string(want)});
    } else {
      for (size_t i = 0; i < fp.size(); ++i) {
        const int j = static_cast<int>(i) / s.sim.layout.num_free;
        if (fp[i] < kJointLower[j] - 1e-12 || fp[i] > kJointUpper[j] + 1e-12) {
          std::ostringstream os;
          os << "value " << i << " (" << kJointNames[j] << ") = " << fp[i]
             << " rad is outside the joint limits [" << kJointLower[j] << ", " << kJointUpper[j]
             << "]";
          issues.push_back({"spline.free_points", os.str()});
        }
      }
    }
  }
  for (const DesignBound& d : s.design) {
    if (d.key.rfind("spring.", 0) == 0 && s.robot == Variant::kConventional) {
      issues.push_back({"design", "'" + d.key + "' is a spring key, and robot = conventional has no spring"});
    }
  }
  {
    bool fraction = false, foot = false, thigh_or_calf = false, heel_or_toe = false, leg = false;
    for (const DesignBound& d : s.design) {
      fraction |= d.key == "leg.thigh_fraction";
      foot |= d.key == "leg.foot_length";
      thigh_or_calf |= d.key == "leg.thigh" || d.key == "leg.calf";
      heel_or_toe |= d.key == "leg.heel" || d.key == "leg.toe";
      leg |= d.key.rfind("leg.", 0) == 0;
    }
    if (fraction && thigh_or_calf) {
      issues.push_back({"design", "leg.thigh_fraction moves leg.thigh and leg.calf: design one or the other"});
    }
    if (foot && heel_or_toe) {
      issues.push_back({"design", "leg.foot_length moves leg.heel and leg.toe: design one or the other"});
    }
    if (leg && s.stable_squat) {
      issues.push_back({"design", "a designed leg starts from q_start as given (leg.start = given): each "
                                  "candidate leg must stand on it, or its motion is infeasible"});
    }
  }
  if (!s.design.empty() && s.search.evaluations == 0) {
    issues.push_back({"design", "design keys are searched by the global stage: search.evaluations must be > 0"});
  }
  for (const std::string& name : s.robust) {
    if (s.robot == Variant::kConventional && IsSpringScenario(name)) {
      issues.push_back({"robust", "'" + name + "' perturbs the spring, and robot = conventional has no spring"});
    }
  }
  if (!s.robust.empty() && !s.design.empty()) {
    issues.push_back({"robust", "a robust objective with design keys is not supported (each design "
                                "would need its own scenarios); use one or the other"});
  }
  CheckStartPosture(&s, &issues);
  if (s.starts == 0 && s.search.evaluations == 0 && !s.free_points) {
    issues.push_back({"starts", "with search.evaluations = 0 at least one start is needed"});
  }
  if (!issues.empty()) throw SpecError(issues);
  return s;
}

json CanonicalJson(const RunSpec& s) {
  json j = json::object();
  for (const RunKeyDef& k : RunKeyDefs()) {
    json v = k.get(s);
    if (k.omit_when_default && v == k.default_value) continue;
    j[k.name] = std::move(v);
  }
  CanonicalZeros(&j);
  return j;
}

std::string RunKey(const RunSpec& spec) {
  return RunKeyOfText(CanonicalJson(spec).dump(), kModelVersion);
}

std::string RunKeyOfText(const std::string& canonical_json, const std::string& model_version) {
  const std::string text = canonical_json + "\nmodel " + model_version;
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(text.data(), text.size(), digest, &len, EVP_sha256(), nullptr);
  std::ostringstream os;
  for (unsigned int i = 0; i < len; ++i) {
    os << std::hex << std::setw(2) << std::setfill('0') << static_cast<int>(digest[i]);
  }
  return os.str();
}

void ApplyDesignArgument(const std::string& arg, json* keys) {
  const size_t eq = arg.find('='), colon = arg.find(':', eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || eq == 0 || colon == std::string::npos) {
    throw SpecError("--design " + arg, "expected KEY=LO:HI, e.g. spring.stiffness=1000:30000");
  }
  const std::string key = arg.substr(0, eq);
  // As in sweep files, a key given twice is a mistake, not "the last wins".
  if (keys->contains("design") && (*keys)["design"].is_object() && (*keys)["design"].contains(key)) {
    throw SpecError("design." + key, "--design given more than once for this key");
  }
  json bounds = json::array();
  for (const std::string& text : {arg.substr(eq + 1, colon - eq - 1), arg.substr(colon + 1)}) {
    json x = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (!x.is_number()) throw SpecError("design." + key, "bound '" + text + "' is not a number");
    bounds.push_back(x);
  }
  (*keys)["design"][key] = bounds;
}

void ApplySetArgument(const std::string& arg, json* keys) {
  const size_t eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw SpecError(arg, "expected KEY=VALUE");
  }
  const std::string key = arg.substr(0, eq), value = arg.substr(eq + 1);
  json parsed = json::parse(value, nullptr, /*allow_exceptions=*/false);
  if (parsed.is_discarded()) {
    std::string lower = value;
    std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
    if (lower == "nan" || lower == "inf" || lower == "-inf" || lower == "infinity" ||
        lower == "-infinity") {
      throw SpecError(key, "must be finite, got " + value);
    }
    parsed = value;  // a bare word: a string
  }
  (*keys)[key] = parsed;
}

}  // namespace jumpsweep
