#include "engine/validate/replay_verdict.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace jumpsweep::validate {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
const char* const kJointNames[3] = {"hip", "knee", "ankle"};

}  // namespace

std::string Verdict::Text() const {
  if (performed) return "performed";
  std::string out;
  for (const auto& r : reasons) out += (out.empty() ? "" : "; ") + r;
  return out;
}

Verdict JudgeReplay(const RunSpec& spec, const MujocoReplay& limited, double comparison_m,
                    const VerdictSettings& settings) {
  Verdict v;
  std::ostringstream o;
  o << std::setprecision(3);
  const auto reason = [&](auto&& write) {
    o.str("");
    write(o);
    v.reasons.push_back(o.str());
  };
  if (!limited.ok) {
    reason([&](std::ostream& s) { s << "the replay failed: " << limited.error; });
    return v;
  }
  if (!limited.torque_limited) reason([&](std::ostream& s) { s << "the replay's servos were not torque-limited"; });
  for (int j = 0; j < 3; ++j) {
    const double e = limited.tracking_error_rad[j] * kRadToDeg;
    if (e > settings.max_tracking_error_deg) {
      reason([&](std::ostream& s) {
        s << kJointNames[j] << " tracking error " << e << " deg exceeds " << settings.max_tracking_error_deg << " deg";
      });
    }
  }
  const double trunk = spec.limits.trunk_angle_deg;
  if (!(std::abs(limited.final_trunk_angle_deg) <= trunk)) {
    reason([&](std::ostream& s) {
      s << "trunk at t_f " << limited.final_trunk_angle_deg << " deg is more than " << trunk
        << " deg from upright";
    });
  }
  const double floor_m = comparison_m - settings.value_tolerance * std::abs(comparison_m);
  if (!(limited.performance_m >= floor_m)) {
    reason([&](std::ostream& s) {
      s << (spec.task == Task::kBroad ? "distance " : "height ") << std::fixed << std::setprecision(4)
        << limited.performance_m << " m is below " << floor_m << " m, the engine's " << comparison_m
        << " m less " << std::defaultfloat << 100 * settings.value_tolerance << " %";
      if (comparison_m > 0) {
        s << " (" << std::fixed << std::setprecision(2) << 100 * (1 - limited.performance_m / comparison_m)
          << " % below it)";
      }
    });
  }
  v.performed = v.reasons.empty();
  return v;
}

}  // namespace jumpsweep::validate
