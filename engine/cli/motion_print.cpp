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
  os << "\ntouchdowns and near misses: " << s.touchdowns.size();
  for (const Touchdown& t : s.touchdowns) {
    os << "; " << (t.point == 0 ? "heel" : "toe") << (t.contact ? " touches down" : " near miss")
       << " at " << t.time_s << " s, " << t.approach_speed_mps << " m/s";
  }
  os << "\nlowest body point: " << s.min_clearance_point << " at " << s.min_clearance_m * 1000
     << " mm above the ground (t = " << s.min_clearance_time_s << " s)\n";
  const char* names[3] = {"hip", "knee", "ankle"};
  for (int j = 0; j < 3; ++j) {
    os << "  " << std::setw(5) << names[j] << ": peak torque " << std::setw(8) << s.peak_torque_Nm[j]
       << " / " << spec.limits.motors.torque_Nm[j] << " N m, peak velocity " << std::setw(8)
       << s.peak_velocity_radps[j] << " / " << spec.limits.velocity_radps << " rad/s\n";
  }
  if (!spec.limits.motors.IsBox()) {
    os << "motor scale needed (max |tau| over the motors' range at speed): "
       << s.feasibility.torque_ratio << " (feasible at <= 1.01)\n";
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

void PrintLadder(std::ostream& os, const LadderJudgement& l) {
  os << std::fixed << std::setprecision(4);
  os << "step ladder (value at h; feasible only if feasible at every step, drift <= limit):\n";
  for (size_t i = 0; i < l.steps.size(); ++i) {
    const MotionSummary& m = l.steps[i];
    os << "  " << std::setw(4) << StepName(l.divisors[i]) << " (" << std::setprecision(6) << l.dt_s[i]
       << std::setprecision(4) << " s): J " << m.performance << " m, torques " << std::setprecision(1)
       << m.peak_torque_Nm[0] << "/" << m.peak_torque_Nm[1] << "/" << m.peak_torque_Nm[2]
       << " N m, fastest touchdown " << std::setprecision(3) << m.max_touchdown_speed_mps * 1000 << " mm/s, "
       << (m.feasibility.feasible ? "feasible" : "infeasible") << std::setprecision(4) << "\n";
  }
  os << "  drift of J_perf: " << l.drift * 100 << " % (at " << StepName(l.drift_divisor) << ")\n";
}

}  // namespace jumpsweep::cli
