#include "engine/model/run_spec.h"

#include <openssl/evp.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <map>
#include <sstream>

namespace jumpsweep {
namespace {

using nlohmann::json;
constexpr double kPi = 3.14159265358979323846;

enum class Kind { kNumber, kInteger, kChoice, kJoints, kFreePoints, kMasses };

// One run key: its type, default, admissible range and meaning.
struct KeyDef {
  std::string name;
  Kind kind;
  json default_value;
  double min = -INFINITY, max = INFINITY;
  bool min_exclusive = false;
  std::vector<std::string> choices;
};

const std::vector<KeyDef>& KeyTable() {
  static const std::vector<KeyDef> table = [] {
    const Weights w;
    const SolverSettings s;
    const SearchSettings g;
    std::vector<KeyDef> t = {
        {"task", Kind::kChoice, "vertical", 0, 0, false, {"vertical", "broad"}},
        {"robot", Kind::kChoice, "biarticular", 0, 0, false,
         {"conventional", "monoarticular", "biarticular"}},
        {"spring.stiffness", Kind::kNumber, 10000.0, 0.0},
        {"spring.activation_angle_deg", Kind::kNumber, -90.0, -180.0, 0.0},
        {"spring.geometry", Kind::kChoice, "pulley", 0, 0, false, {"pulley", "attachment"}},
        {"spring.law", Kind::kChoice, "tension", 0, 0, false, {"tension", "linear"}},
        {"spring.r_knee", Kind::kNumber, 0.030, 0.0, 1.0},
        {"spring.r_ankle", Kind::kNumber, 0.030, 0.0, 1.0},
        {"masses", Kind::kMasses, "paper"},
        {"t_final", Kind::kNumber, nullptr, 0.0, 10.0, true},  // default by task
        {"dt", Kind::kNumber, 0.005, 0.0, 0.1, true},
        {"friction", Kind::kNumber, 0.6, 0.0, 10.0},
        {"q_start", Kind::kJoints, json::array({1.919, -2.094, 0.873})},
        {"q_final", Kind::kJoints, json::array({0.175, -0.262, -1.047})},
        {"limits.torque", Kind::kNumber, 20.0, 0.0, 1e6, true},
        {"limits.velocity", Kind::kNumber, 20.0, 0.0, 1e6, true},
        {"limits.velocity_on", Kind::kChoice, "samples", 0, 0, false, {"samples", "control_points"}},
        {"limits.jumps", Kind::kInteger, 1, -1, 100},  // -1: any number (the rule is off)
        {"limits.body_clearance_m", Kind::kNumber, 0.0, -10.0, 10.0},
        {"spline.free", Kind::kInteger, 5, 1, 30},
        {"spline.clamp_start", Kind::kInteger, 3, 3, 10},
        {"spline.clamp_end", Kind::kInteger, 3, 3, 10},
        {"spline.free_points", Kind::kFreePoints, nullptr},
        {"starts", Kind::kInteger, 3, 0, 256},
        {"seed", Kind::kInteger, 0, 0, 2147483647},
        {"weights.performance", Kind::kNumber, w.performance, 0.0, 1e9},
        {"weights.torque", Kind::kNumber, w.torque, 0.0, 1e9},
        {"weights.velocity", Kind::kNumber, w.velocity, 0.0, 1e9},
        {"weights.posture", Kind::kNumber, w.posture, 0.0, 1e9},
        {"weights.rate", Kind::kNumber, w.rate, 0.0, 1e9},
        {"weights.drift", Kind::kNumber, w.drift, 0.0, 1e9},
        {"weights.height", Kind::kNumber, w.height, 0.0, 1e9},
        {"solver.max_iterations", Kind::kInteger, s.max_iterations, 0, 100000},
        {"solver.function_tolerance", Kind::kNumber, s.function_tolerance, 0.0, 1.0, true},
        {"solver.gradient_tolerance", Kind::kNumber, s.gradient_tolerance, 0.0, 1.0, true},
        {"solver.parameter_tolerance", Kind::kNumber, s.parameter_tolerance, 0.0, 1.0, true},
        {"solver.continuation_stages", Kind::kInteger, s.continuation_stages, 1, 5},
        {"search.evaluations", Kind::kInteger, g.evaluations, 0, 100000000},
        {"search.sigma0", Kind::kNumber, g.sigma0, 0.0, 10.0, true},
        {"search.popsize", Kind::kInteger, g.popsize, 0, 100000},
        {"search.polish", Kind::kInteger, g.polish, 0, 256},
        {"search.penalty", Kind::kNumber, g.penalty, 0.0, 1e6},
    };
    return t;
  }();
  return table;
}

// Unknown keys longer than this are cut in messages and get no suggestion.
constexpr size_t kMaxKeyEcho = 64;

// -0 and 0 are one value: numbers equal to zero are written as 0.0, so that
// they give one run key.
void CanonicalZeros(json* j) {
  if (j->is_number_float() && j->get<double>() == 0.0) {
    *j = 0.0;
  } else if (j->is_array() || j->is_object()) {
    for (auto& x : *j) CanonicalZeros(&x);
  }
}

const KeyDef* FindKey(const std::string& name) {
  for (const auto& k : KeyTable()) {
    if (k.name == name) return &k;
  }
  return nullptr;
}


std::string Describe(const json& v) {
  std::string s = v.dump();
  return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}

std::string RangeText(const KeyDef& k) {
  std::ostringstream os;
  os << (k.min_exclusive ? "> " : ">= ") << k.min;
  if (std::isfinite(k.max)) os << " and <= " << k.max;
  return os.str();
}

// Checks a number against the key's range; appends an issue if not.
void CheckNumber(const KeyDef& k, const json& v, const std::string& key,
                 std::vector<SpecIssue>* issues) {
  if (!v.is_number() || v.is_boolean()) {
    issues->push_back({key, "must be a number, got " + Describe(v)});
    return;
  }
  const double x = v.get<double>();
  if (!std::isfinite(x)) {
    issues->push_back({key, "must be finite, got " + Describe(v)});
  } else if (x < k.min || (k.min_exclusive && x == k.min) || x > k.max) {
    std::ostringstream os;
    os << "out of range: " << x << " (must be " << RangeText(k) << ")";
    issues->push_back({key, os.str()});
  }
}

const std::array<double, 3> kJointMin{-kPi, -kPi, -kPi};
const std::array<double, 3> kJointMax{kPi, 0.0, kPi};
const char* kJointNames[3] = {"hip", "knee", "ankle"};

void CheckJoints(const json& v, const std::string& key, std::vector<SpecIssue>* issues) {
  if (!v.is_array() || v.size() != 3) {
    issues->push_back({key, "must be an array of 3 numbers (hip, knee, ankle; rad), got " +
                                Describe(v)});
    return;
  }
  for (int j = 0; j < 3; ++j) {
    if (!v[j].is_number() || v[j].is_boolean()) {
      issues->push_back({key, std::string(kJointNames[j]) + " must be a number"});
    } else {
      const double x = v[j].get<double>();
      if (!std::isfinite(x) || x < kJointMin[j] - 1e-12 || x > kJointMax[j] + 1e-12) {
        std::ostringstream os;
        os << kJointNames[j] << " angle " << x << " rad is outside the joint limits ["
           << kJointMin[j] << ", " << kJointMax[j] << "]";
        issues->push_back({key, os.str()});
      }
    }
  }
}

void CheckMasses(const json& v, const std::string& key, std::vector<SpecIssue>* issues) {
  if (v.is_string()) {
    try {
      MassSetByName(v.get<std::string>());
    } catch (const std::invalid_argument& e) {
      issues->push_back({key, e.what()});
    }
    return;
  }
  if (!v.is_object()) {
    issues->push_back({key, "must be a set name (paper, I..V) or {trunk, thigh, calf, foot} in kg"});
    return;
  }
  for (const char* link : {"trunk", "thigh", "calf", "foot"}) {
    if (!v.contains(link)) issues->push_back({key + "." + link, "missing link mass"});
  }
  for (auto it = v.begin(); it != v.end(); ++it) {
    const std::string sub = key + "." + it.key();
    if (it.key() != "trunk" && it.key() != "thigh" && it.key() != "calf" && it.key() != "foot") {
      issues->push_back({sub, "unknown link (expected trunk, thigh, calf, foot)"});
    } else if (!it->is_number() || it->is_boolean() || !std::isfinite(it->get<double>()) ||
               it->get<double>() <= 0.0 || it->get<double>() > 1000.0) {
      issues->push_back({sub, "link mass must be a number > 0 and <= 1000 kg, got " +
                                  Describe(*it)});
    }
  }
}

double Num(const json& keys, const std::string& k) { return keys.at(k).get<double>(); }
int Int(const json& keys, const std::string& k) { return keys.at(k).get<int>(); }
std::string Str(const json& keys, const std::string& k) { return keys.at(k).get<std::string>(); }

std::array<double, 3> Joints(const json& v) { return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()}; }

}  // namespace

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

SpecError::SpecError(std::vector<SpecIssue> issues)
    : std::invalid_argument([&] {
        std::string msg;
        for (const auto& i : issues) msg += (msg.empty() ? "" : "\n") + i.key + ": " + i.message;
        return msg;
      }()),
      issues_(std::move(issues)) {}

const char* TaskName(Task t) { return t == Task::kVertical ? "vertical" : "broad"; }

const std::vector<std::string>& RunKeyNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& k : KeyTable()) n.push_back(k.name);
    return n;
  }();
  return names;
}

std::string ClosestRunKey(const std::string& key) {
  std::string best;
  size_t best_d = SIZE_MAX;
  for (const auto& name : RunKeyNames()) {
    const size_t d = EditDistance(key, name);
    if (d < best_d) best_d = d, best = name;
  }
  return best;
}

std::vector<SpecIssue> CheckRunKeys(const json& keys, const std::string& where) {
  std::vector<SpecIssue> issues;
  const std::string pre = where.empty() ? "" : where + ": ";
  if (!keys.is_object()) {
    issues.push_back({where.empty() ? "run keys" : where, "must be a JSON object of run keys"});
    return issues;
  }
  for (auto it = keys.begin(); it != keys.end(); ++it) {
    const std::string key = pre + it.key();
    const KeyDef* k = FindKey(it.key());
    if (!k) {
      // Long names are neither echoed whole nor compared (edit distance is quadratic).
      if (it.key().size() > kMaxKeyEcho) {
        issues.push_back({pre + it.key().substr(0, kMaxKeyEcho) + "...",
                          "unknown key (" + std::to_string(it.key().size()) + " characters)"});
      } else {
        issues.push_back({key, "unknown key (did you mean '" + ClosestRunKey(it.key()) + "'?)"});
      }
      continue;
    }
    const json& v = *it;
    if (v.is_null() && (k->kind == Kind::kFreePoints || k->name == "t_final")) continue;
    switch (k->kind) {
      case Kind::kNumber:
        CheckNumber(*k, v, key, &issues);
        break;
      case Kind::kInteger:
        if (!v.is_number_integer() &&
            !(v.is_number_float() && std::floor(v.get<double>()) == v.get<double>())) {
          issues.push_back({key, "must be an integer, got " + Describe(v)});
        } else {
          CheckNumber(*k, v, key, &issues);
        }
        break;
      case Kind::kChoice: {
        std::string list;
        for (const auto& c : k->choices) list += (list.empty() ? "" : ", ") + c;
        if (!v.is_string() ||
            std::find(k->choices.begin(), k->choices.end(), v.get<std::string>()) ==
                k->choices.end()) {
          issues.push_back({key, "must be one of " + list + ", got " + Describe(v)});
        }
        break;
      }
      case Kind::kJoints:
        CheckJoints(v, key, &issues);
        break;
      case Kind::kMasses:
        CheckMasses(v, key, &issues);
        break;
      case Kind::kFreePoints:
        if (!v.is_array()) {
          issues.push_back({key, "must be an array of 3 x spline.free numbers (rad)"});
        } else {
          for (const auto& x : v) {
            if (!x.is_number() || x.is_boolean() || !std::isfinite(x.get<double>())) {
              issues.push_back({key, "must hold finite numbers only, got " + Describe(x)});
              break;
            }
          }
        }
        break;
    }
  }
  return issues;
}

RunSpec ResolveRunSpec(const json& given) {
  std::vector<SpecIssue> issues = CheckRunKeys(given);
  if (!issues.empty()) throw SpecError(issues);
  // Defaults first, then the given keys.
  json keys = json::object();
  for (const auto& k : KeyTable()) keys[k.name] = k.default_value;
  for (auto it = given.begin(); it != given.end(); ++it) keys[it.key()] = *it;
  const std::string task = Str(keys, "task");
  if (keys["t_final"].is_null()) keys["t_final"] = task == "broad" ? 0.8 : 0.5;

  RunSpec s;
  s.task = task == "broad" ? Task::kBroad : Task::kVertical;
  const std::string robot = Str(keys, "robot");
  s.robot = robot == "conventional"    ? Variant::kConventional
            : robot == "monoarticular" ? Variant::kMonoarticular
                                       : Variant::kBiarticular;
  s.spring.stiffness_N_per_m = Num(keys, "spring.stiffness");
  s.activation_angle_deg = Num(keys, "spring.activation_angle_deg");
  s.spring.activation_angle_rad = s.activation_angle_deg * kPi / 180.0;
  s.spring.geometry =
      Str(keys, "spring.geometry") == "pulley" ? SpringGeometry::kPulley : SpringGeometry::kAttachment;
  s.spring.law = Str(keys, "spring.law") == "tension" ? SpringLaw::kTension : SpringLaw::kLinear;
  s.spring.r_knee_m = Num(keys, "spring.r_knee");
  s.spring.r_ankle_m = Num(keys, "spring.r_ankle");
  const json& m = keys["masses"];
  if (m.is_string()) {
    s.masses_name = m.get<std::string>();
    s.masses = MassSetByName(s.masses_name);
  } else {
    s.masses_name = "";
    s.masses = {m["trunk"].get<double>(), m["thigh"].get<double>(), m["calf"].get<double>(),
                m["foot"].get<double>()};
  }
  s.sim.t_final_s = Num(keys, "t_final");
  s.sim.dt_s = Num(keys, "dt");
  s.sim.friction = Num(keys, "friction");
  s.sim.q_start = Joints(keys["q_start"]);
  s.sim.q_final = Joints(keys["q_final"]);
  s.sim.layout.num_free = Int(keys, "spline.free");
  s.sim.layout.clamp_start = Int(keys, "spline.clamp_start");
  s.sim.layout.clamp_end = Int(keys, "spline.clamp_end");
  s.torque_limit_Nm = Num(keys, "limits.torque");
  s.velocity_limit_radps = Num(keys, "limits.velocity");
  s.velocity_on = Str(keys, "limits.velocity_on") == "samples" ? VelocityOn::kSamples
                                                               : VelocityOn::kControlPoints;
  s.jumps = Int(keys, "limits.jumps");
  s.body_clearance_m = Num(keys, "limits.body_clearance_m");
  s.starts = Int(keys, "starts");
  s.seed = Int(keys, "seed");
  s.weights = {Num(keys, "weights.performance"), Num(keys, "weights.torque"),
               Num(keys, "weights.velocity"),    Num(keys, "weights.posture"),
               Num(keys, "weights.rate"),        Num(keys, "weights.drift"),
               Num(keys, "weights.height")};
  s.solver = {Int(keys, "solver.max_iterations"), Num(keys, "solver.function_tolerance"),
              Num(keys, "solver.gradient_tolerance"), Num(keys, "solver.parameter_tolerance"),
              Int(keys, "solver.continuation_stages")};
  s.search = {Int(keys, "search.evaluations"), Num(keys, "search.sigma0"),
              Int(keys, "search.popsize"), Int(keys, "search.polish"),
              Num(keys, "search.penalty")};

  // Cross-key checks.
  const double ratio = s.sim.t_final_s / s.sim.dt_s;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    std::ostringstream os;
    os << "t_final = " << s.sim.t_final_s << " s is not a multiple of dt = " << s.sim.dt_s
       << " s (t_final / dt = " << ratio << ")";
    issues.push_back({"t_final", os.str()});
  } else if (std::round(ratio) > 100000) {
    issues.push_back({"dt", "more than 100000 steps"});
  }
  if (!keys["spline.free_points"].is_null()) {
    const json& fp = keys["spline.free_points"];
    const size_t want = 3 * static_cast<size_t>(s.sim.layout.num_free);
    if (fp.size() != want) {
      issues.push_back({"spline.free_points", "has " + std::to_string(fp.size()) +
                                                  " values, expected 3 x spline.free = " +
                                                  std::to_string(want)});
    } else {
      std::vector<double> pts;
      for (size_t i = 0; i < fp.size(); ++i) {
        const int j = static_cast<int>(i) / s.sim.layout.num_free;
        const double x = fp[i].get<double>();
        if (x < kJointMin[j] - 1e-12 || x > kJointMax[j] + 1e-12) {
          std::ostringstream os;
          os << "value " << i << " (" << kJointNames[j] << ") = " << x
             << " rad is outside the joint limits [" << kJointMin[j] << ", " << kJointMax[j]
             << "]";
          issues.push_back({"spline.free_points", os.str()});
        }
        pts.push_back(x);
      }
      s.free_points = pts;
    }
  }
  if (s.starts == 0 && s.search.evaluations == 0 && !s.free_points) {
    issues.push_back({"starts", "with search.evaluations = 0 at least one start is needed"});
  }
  if (!issues.empty()) throw SpecError(issues);
  return s;
}

json CanonicalJson(const RunSpec& s) {
  json j = json::object();
  j["task"] = TaskName(s.task);
  j["robot"] = VariantName(s.robot);
  j["spring.stiffness"] = s.spring.stiffness_N_per_m;
  j["spring.activation_angle_deg"] = s.activation_angle_deg;
  j["spring.geometry"] = GeometryName(s.spring.geometry);
  j["spring.law"] = LawName(s.spring.law);
  j["spring.r_knee"] = s.spring.r_knee_m;
  j["spring.r_ankle"] = s.spring.r_ankle_m;
  if (!s.masses_name.empty()) {
    j["masses"] = s.masses_name;
  } else {
    j["masses"] = {{"trunk", s.masses.trunk_kg}, {"thigh", s.masses.thigh_kg},
                   {"calf", s.masses.calf_kg}, {"foot", s.masses.foot_kg}};
  }
  j["t_final"] = s.sim.t_final_s;
  j["dt"] = s.sim.dt_s;
  j["friction"] = s.sim.friction;
  j["q_start"] = s.sim.q_start;
  j["q_final"] = s.sim.q_final;
  j["limits.torque"] = s.torque_limit_Nm;
  j["limits.velocity"] = s.velocity_limit_radps;
  j["limits.velocity_on"] = s.velocity_on == VelocityOn::kSamples ? "samples" : "control_points";
  j["limits.jumps"] = s.jumps;
  j["limits.body_clearance_m"] = s.body_clearance_m;
  j["spline.free"] = s.sim.layout.num_free;
  j["spline.clamp_start"] = s.sim.layout.clamp_start;
  j["spline.clamp_end"] = s.sim.layout.clamp_end;
  j["spline.free_points"] = s.free_points ? json(*s.free_points) : json(nullptr);
  j["starts"] = s.starts;
  j["seed"] = s.seed;
  j["weights.performance"] = s.weights.performance;
  j["weights.torque"] = s.weights.torque;
  j["weights.velocity"] = s.weights.velocity;
  j["weights.posture"] = s.weights.posture;
  j["weights.rate"] = s.weights.rate;
  j["weights.drift"] = s.weights.drift;
  j["weights.height"] = s.weights.height;
  j["solver.max_iterations"] = s.solver.max_iterations;
  j["solver.function_tolerance"] = s.solver.function_tolerance;
  j["solver.gradient_tolerance"] = s.solver.gradient_tolerance;
  j["solver.parameter_tolerance"] = s.solver.parameter_tolerance;
  j["solver.continuation_stages"] = s.solver.continuation_stages;
  j["search.evaluations"] = s.search.evaluations;
  j["search.sigma0"] = s.search.sigma0;
  j["search.popsize"] = s.search.popsize;
  j["search.polish"] = s.search.polish;
  j["search.penalty"] = s.search.penalty;
  CanonicalZeros(&j);
  return j;
}

std::string RunKey(const RunSpec& spec) {
  const std::string text = CanonicalJson(spec).dump() + "\nmodel " + kModelVersion;
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(text.data(), text.size(), digest, &len, EVP_sha256(), nullptr);
  std::ostringstream os;
  for (unsigned int i = 0; i < len; ++i) {
    os << std::hex << std::setw(2) << std::setfill('0') << static_cast<int>(digest[i]);
  }
  return os.str();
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
