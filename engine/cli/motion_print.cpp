#include "engine/cli/motion_print.h"

#include <iomanip>

namespace jumpsweep::cli {

void PrintMotionSummary(std::ostream& os, const RunSpec& spec, const MotionSummary& s) {
  os << std::fixed << std::setprecision(4);
  os << "take-off: ";
  if (s.takeoff_time_s >= 0) os << s.takeoff_time_s << " s\n"; else os << "no jump\n";
  os << "flights: " << s.jumps << " jump(s), " << s.unweightings << " unweighting(s)";
  for (const Flight& f : s.flights) {
    os << "; " << (f.jump ? "jump" : f.unweighting ? "unweighting" : "hop") << " at "
       << f.takeoff_time_s << " s for " << f.duration_s * 1000 << " ms, vz " << f.takeoff_vz_mps
       << " m/s";
  }
  os << "\nlowest body point: " << s.min_clearance_point << " at " << s.min_clearance_m * 1000
     << " mm above the ground (t = " << s.min_clearance_time_s << " s)\n";
  const char* names[3] = {"hip", "knee", "ankle"};
  for (int j = 0; j < 3; ++j) {
    os << "  " << std::setw(5) << names[j] << ": peak torque " << std::setw(8) << s.peak_torque_Nm[j]
       << " / " << spec.torque_limit_Nm << " N m, peak velocity " << std::setw(8)
       << s.peak_velocity_radps[j] << " / " << spec.velocity_limit_radps << " rad/s\n";
  }
  if (spec.robot == Variant::kConventional) return;
  if (s.spring_engaged) {
    os << "spring: engaged at " << s.engage_time_s << " s (l0 = " << s.rest_length_m
       << " m), peak tension " << s.peak_spring_tension_N << " N, energy stored "
       << s.peak_spring_energy_J << " J\n";
  } else {
    os << "spring: never engaged (the knee never reaches theta0)\n";
  }
}

}  // namespace jumpsweep::cli
