#include "engine/spec/design.h"

#include <algorithm>
#include <cmath>

#include "engine/common/check.h"
#include "engine/spec/run_keys.h"

namespace jumpsweep {
namespace {

constexpr const char* kLinks[4] = {"trunk", "thigh", "calf", "foot"};

double* LinkMass(MassSet* m, int link) {
  double* links[4] = {&m->trunk_kg, &m->thigh_kg, &m->calf_kg, &m->foot_kg};
  return links[link];
}

// The spec's own number behind a design coordinate that is one (a leg
// length, the spring's stiffness, a moment arm, the activation angle in
// deg), or nullptr: the one map from a coordinate's name to its field, for
// reading and for writing (Spec: RunSpec or const RunSpec).
template <class Spec>
auto DirectField(Spec& s, const std::string& name) -> decltype(&s.leg.trunk_m) {
  if (name == "leg.trunk") return &s.leg.trunk_m;
  if (name == "leg.thigh") return &s.leg.thigh_m;
  if (name == "leg.calf") return &s.leg.calf_m;
  if (name == "leg.heel") return &s.leg.heel_m;
  if (name == "leg.toe") return &s.leg.toe_m;
  if (name == "spring.stiffness") return &s.spring.stiffness_N_per_m;
  if (name == "spring.activation_angle_deg") return &s.activation_angle_deg;
  if (name == "spring.r_knee") return &s.spring.r_knee_m;
  if (name == "spring.r_ankle") return &s.spring.r_ankle_m;
  return nullptr;
}

// Sets spring or leg design coordinate `name` to v (its unit; the
// activation angle in deg and, derived, rad). leg.thigh_fraction keeps
// thigh + calf; leg.foot_length keeps heel : toe. False when `name` is
// neither.
bool SetSpringOrLegCoordinate(RunSpec* s, const std::string& name, double v) {
  LegGeometry& g = s->leg;
  if (double* field = DirectField(*s, name)) {
    *field = v;
    if (name == "spring.activation_angle_deg") s->spring.activation_angle_rad = v * 3.14159265358979323846 / 180.0;
  } else if (name == "leg.thigh_fraction") {
    const double total = g.thigh_m + g.calf_m;
    g.thigh_m = total * v;
    g.calf_m = total - g.thigh_m;
  } else if (name == "leg.foot_length") {
    const double scale = v / (g.heel_m + g.toe_m);
    g.heel_m *= scale;
    g.toe_m *= scale;
  } else {
    return false;
  }
  return true;
}

}  // namespace

std::string DesignUnit(const std::string& name) {
  if (name.rfind("masses.", 0) == 0) return "kg";
  if (name == "leg.foot_length") return "m";
  const RunKeyDef* key = FindRunKey(name);
  return key ? key->unit : "";  // leg.thigh_fraction: a ratio
}

double DesignCoordinateValue(const RunSpec& s, const std::string& name) {
  const LegGeometry& g = s.leg;
  if (const double* field = DirectField(s, name)) return *field;
  if (name == "leg.thigh_fraction") return g.thigh_m / (g.thigh_m + g.calf_m);
  if (name == "leg.foot_length") return g.heel_m + g.toe_m;
  MassSet m = s.masses;
  for (int i = 0; i < 4; ++i) {
    if (name == std::string("masses.") + kLinks[i]) return *LinkMass(&m, i);
  }
  JS_CHECK(false, "unknown design coordinate '" + name + "'");
  return 0;
}

std::vector<double> DesignOfDonor(const RunSpec& spec, const RunSpec& donor) {
  const std::vector<DesignCoordinate> coords = DesignCoordinates(spec);
  std::vector<double> v;
  for (const DesignCoordinate& c : coords) v.push_back(DesignCoordinateValue(donor, c.name));
  // The mass weights w_i give m_i = M w_i / sum(w), so any c m_i (c > 0)
  // realizes the donor's masses m_i exactly (same total). Pick c in
  // [lo / min m, hi / max m], nearest 1, when that range is not empty: a
  // realized mass may lie outside [lo, hi] (a trunk of 3.69 kg from weights
  // in [0.2, 3]) and clamping it would replay the motion at other masses.
  std::vector<size_t> mass;
  for (size_t i = 0; i < coords.size(); ++i) {
    if (coords[i].name.rfind("masses.", 0) == 0) mass.push_back(i);
  }
  if (!mass.empty()) {
    double c_lo = 0, c_hi = INFINITY;
    for (size_t i : mass) {
      if (!(v[i] > 0)) c_hi = -1;  // no scale realizes a zero mass
      else c_lo = std::max(c_lo, coords[i].lo / v[i]), c_hi = std::min(c_hi, coords[i].hi / v[i]);
    }
    // A winner on the bounds' edge gives c_lo = c_hi up to round-off.
    if (c_lo <= c_hi * (1 + 1e-12)) {
      const double c = std::clamp(1.0, std::min(c_lo, c_hi), c_hi);
      for (size_t i : mass) v[i] *= c;
    }
  }
  for (size_t i = 0; i < coords.size(); ++i) v[i] = std::clamp(v[i], coords[i].lo, coords[i].hi);
  return v;
}

const std::vector<std::string>& DesignKeyNames() {
  static const std::vector<std::string> names = {
      "spring.stiffness", "spring.activation_angle_deg", "spring.r_knee", "spring.r_ankle", "masses",
      "leg.trunk", "leg.thigh", "leg.calf", "leg.heel", "leg.toe", "leg.thigh_fraction", "leg.foot_length"};
  return names;
}

std::vector<DesignCoordinate> DesignCoordinates(const RunSpec& spec) {
  std::vector<DesignCoordinate> out;
  for (const DesignBound& d : spec.design) {
    if (d.key == "masses") {
      for (const char* link : kLinks) out.push_back({std::string("masses.") + link, d.lo, d.hi});
    } else {
      out.push_back({d.key, d.lo, d.hi});
    }
  }
  return out;
}

std::vector<double> NominalDesign(const RunSpec& spec) {
  std::vector<double> v;
  for (const DesignCoordinate& c : DesignCoordinates(spec)) {
    v.push_back(std::clamp(DesignCoordinateValue(spec, c.name), c.lo, c.hi));
  }
  return v;
}

RunSpec DesignedSpec(const RunSpec& spec, const std::vector<double>& values) {
  const std::vector<DesignCoordinate> coords = DesignCoordinates(spec);
  JS_CHECK(values.size() == coords.size(), "design has " + std::to_string(coords.size()) +
                                               " coordinates, got " + std::to_string(values.size()));
  RunSpec s = spec;
  s.design.clear();
  bool masses = false;
  MassSet w;
  for (size_t i = 0; i < coords.size(); ++i) {
    const double v = std::clamp(values[i], coords[i].lo, coords[i].hi);
    const std::string& n = coords[i].name;
    if (!SetSpringOrLegCoordinate(&s, n, v)) {
      for (int l = 0; l < 4; ++l) {
        if (n == std::string("masses.") + kLinks[l]) *LinkMass(&w, l) = v, masses = true;
      }
    }
  }
  if (masses) {
    // m_i = M w_i / sum(w): the total stays the run's own.
    const double total = spec.masses.trunk_kg + spec.masses.thigh_kg + spec.masses.calf_kg +
                         spec.masses.foot_kg;
    const double sum = w.trunk_kg + w.thigh_kg + w.calf_kg + w.foot_kg;
    for (int l = 0; l < 4; ++l) *LinkMass(&s.masses, l) = total * *LinkMass(&w, l) / sum;
    s.masses_name = "";
  }
  return s;
}

RunSpec ApplyDesignValues(const RunSpec& spec,
                          const std::vector<std::pair<std::string, double>>& values) {
  RunSpec s = spec;
  s.design.clear();
  for (const auto& [n, v] : values) {
    if (!SetSpringOrLegCoordinate(&s, n, v)) {
      bool known = false;
      for (int l = 0; l < 4; ++l) {
        if (n == std::string("masses.") + kLinks[l]) *LinkMass(&s.masses, l) = v, known = true;
      }
      JS_CHECK(known, "unknown design coordinate '" + n + "'");
      s.masses_name = "";
    }
  }
  return s;
}

std::optional<RunSpec> SpecAtStoredDesign(const RunSpec& spec, const nlohmann::json& design) {
  if (!design.is_object()) return std::nullopt;
  std::vector<std::pair<std::string, double>> values;
  const std::vector<DesignCoordinate> coords = DesignCoordinates(spec);
  for (const DesignCoordinate& c : coords) {
    const auto it = design.find(c.name);
    if (it == design.end() || !it->is_number() || !std::isfinite(it->get<double>())) return std::nullopt;
    values.emplace_back(c.name, it->get<double>());
  }
  if (design.size() != coords.size()) return std::nullopt;
  return ApplyDesignValues(spec, values);
}

std::vector<std::pair<std::string, double>> DesignValues(const RunSpec& spec,
                                                         const RunSpec& designed) {
  std::vector<std::pair<std::string, double>> out;
  for (const DesignCoordinate& c : DesignCoordinates(spec)) out.push_back({c.name, DesignCoordinateValue(designed, c.name)});
  return out;
}

double ToSearchUnits(const DesignCoordinate& c, double value) {
  return kDesignSpan * (value - c.lo) / (c.hi - c.lo);
}

double FromSearchUnits(const DesignCoordinate& c, double u) {
  const double t = std::clamp(u, 0.0, kDesignSpan) / kDesignSpan;  // in [0, 1], 1 exactly at the top
  return t >= 1.0 ? c.hi : c.lo + (c.hi - c.lo) * t;
}

}  // namespace jumpsweep
