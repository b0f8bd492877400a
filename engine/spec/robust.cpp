#include "engine/spec/robust.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace jumpsweep {
namespace {

std::string Percent(double f) {
  std::ostringstream o;
  o << (f > 0 ? "+" : "") << f * 100 << "%";
  return o.str();
}

}  // namespace

std::vector<std::pair<std::string, RunSpec>> RobustnessScenarios(const RunSpec& spec,
                                                                 const RobustnessSettings& rs) {
  RunSpec base = spec;
  base.robust.clear();
  std::vector<std::pair<std::string, RunSpec>> out;
  for (double mu : rs.frictions) {
    RunSpec s = base;
    s.sim.friction = mu;
    std::ostringstream name;
    name << "friction=" << mu;
    out.emplace_back(name.str(), s);
  }
  // Each link's mass on its own (MakeRobotModel scales its inertia with it).
  const std::pair<const char*, double MassSet::*> links[] = {{"trunk", &MassSet::trunk_kg},
                                                             {"thigh", &MassSet::thigh_kg},
                                                             {"calf", &MassSet::calf_kg},
                                                             {"foot", &MassSet::foot_kg}};
  for (const auto& [name, member] : links) {
    for (double sign : {+1.0, -1.0}) {
      RunSpec s = base;
      s.masses_name.clear();
      s.masses.*member *= 1 + sign * rs.mass_fraction;
      out.emplace_back(std::string("mass.") + name + Percent(sign * rs.mass_fraction), s);
    }
  }
  if (spec.robot != Variant::kConventional) {
    for (double sign : {+1.0, -1.0}) {
      RunSpec s = base;
      s.spring.stiffness_N_per_m *= 1 + sign * rs.stiffness_fraction;
      out.emplace_back("stiffness" + Percent(sign * rs.stiffness_fraction), s);
    }
    for (double sign : {+1.0, -1.0}) {
      RunSpec s = base;
      s.activation_angle_deg += sign * rs.activation_angle_deg;
      s.spring.activation_angle_rad = s.activation_angle_deg * M_PI / 180.0;
      std::ostringstream name;
      name << "activation" << (sign > 0 ? "+" : "-") << rs.activation_angle_deg << "deg";
      out.emplace_back(name.str(), s);
    }
  }
  return out;
}

const std::vector<std::string>& RobustScenarioNames() {
  static const std::vector<std::string> names = [] {
    RunSpec spring_robot;  // biarticular by default: every scenario
    std::vector<std::string> n;
    for (const auto& [name, s] : RobustnessScenarios(spring_robot)) n.push_back(name);
    return n;
  }();
  return names;
}

bool IsSpringScenario(const std::string& name) {
  return name.rfind("stiffness", 0) == 0 || name.rfind("activation", 0) == 0;
}

std::vector<std::pair<std::string, RunSpec>> RobustSpecs(const RunSpec& spec) {
  std::vector<std::pair<std::string, RunSpec>> out;
  if (spec.robust.empty()) return out;
  for (auto& [name, s] : RobustnessScenarios(spec)) {
    if (std::find(spec.robust.begin(), spec.robust.end(), name) != spec.robust.end()) {
      out.emplace_back(name, std::move(s));
    }
  }
  return out;
}

}  // namespace jumpsweep
