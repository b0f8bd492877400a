#include "engine/spec/robust.h"

#include "engine/spec/design.h"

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
  // One coordinate changed, through the design keys' own setter (a link's
  // mass: MakeRobotModel scales its inertia with it; the activation angle:
  // deg and rad together).
  const auto set = [&](const std::string& coordinate, double value) {
    return ApplyDesignValues(base, {{coordinate, value}});
  };
  const auto value = [&](const std::string& coordinate) { return DesignCoordinateValue(base, coordinate); };
  for (const char* link : {"trunk", "thigh", "calf", "foot"}) {
    for (double sign : {+1.0, -1.0}) {
      out.emplace_back(std::string("mass.") + link + Percent(sign * rs.mass_fraction),
                       set(std::string("masses.") + link,
                           value(std::string("masses.") + link) * (1 + sign * rs.mass_fraction)));
    }
  }
  if (spec.robot != Variant::kConventional) {
    for (double sign : {+1.0, -1.0}) {
      out.emplace_back("stiffness" + Percent(sign * rs.stiffness_fraction),
                       set("spring.stiffness",
                           value("spring.stiffness") * (1 + sign * rs.stiffness_fraction)));
    }
    for (double sign : {+1.0, -1.0}) {
      std::ostringstream name;
      name << "activation" << (sign > 0 ? "+" : "-") << rs.activation_angle_deg << "deg";
      out.emplace_back(name.str(), set("spring.activation_angle_deg",
                                       value("spring.activation_angle_deg") + sign * rs.activation_angle_deg));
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
