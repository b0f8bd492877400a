#include "engine/sim/summary.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace jumpsweep {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
// Graded violation of a motion whose simulation failed.
constexpr double kFailedViolation = 1e3;

const char* kBodyPointNames[] = {"ankle", "knee", "hip", "trunk top"};

// Past the no-load speed a driving motor has no torque to give: the motor
// scale such a motion needs (Feasibility::torque_ratio).
constexpr double kNoMotorScale = 1e9;

// The torque rule of a speed-dependent motor (MODEL.md §7, "Actuators"): at
// every step k and joint j, tau_kj within the range of motors.Scaled(1.01)
// at the step's mean joint speed omega = (qdot_j(t_k) + qdot_j(t_{k+1})) / 2
// (the rate of the step's power). Graded per joint: its largest excess over
// the steps, in units of 1.01 tau_s,j. Also sets f->torque_ratio.
template <typename Violate>
void MotorRule(const FeasibilityLimits& lim, const Trajectory<double>& tr, int last_step,
               Feasibility* f, Violate&& violate) {
  const Motors& m = lim.motors;
  const Motors judged = m.Scaled(lim.limit_slack);
  for (int j = 0; j < 3; ++j) {
    double worst = 0, worst_tau = 0, worst_omega = 0, worst_t = 0;
    for (int k = 0; k < last_step; ++k) {
      const double omega = 0.5 * (tr.v[k](3 + j) + tr.v[k + 1](3 + j));
      const double tau = tr.tau[k](j);
      const TorqueBounds<double> b = TorqueRange(m, j, omega);
      const double allowed = tau >= 0 ? b.upper : -b.lower;  // N m in tau's direction
      if (tau != 0) {
        const double need = allowed > 0 ? std::abs(tau) / allowed : kNoMotorScale;
        f->torque_ratio = std::max(f->torque_ratio, std::min(need, kNoMotorScale));
      }
      const double e = TorqueExcess(judged, j, tau, omega);
      if (e > worst) worst = e, worst_tau = tau, worst_omega = omega, worst_t = k * tr.dt_s;
    }
    if (worst > 0) {
      violate(worst / judged.torque_Nm[j], [&](std::ostream& o) {
        const TorqueBounds<double> b = TorqueRange(judged, j, worst_omega);
        o << kJointNames[j] << " torque " << worst_tau << " N m at " << worst_omega
          << " rad/s (step at t = " << worst_t << " s) is outside the motor's range x 1.01 there, ["
          << b.lower << ", " << b.upper << "] N m";
      });
    }
  }
}

}  // namespace

double StandingComHeight(const RobotModel& m) {
  // Standing straight: each link's COM at its local height above its lower
  // joint (the foot's below the ankle).
  const auto& c = m.com_local_m;
  const double z[kNumLinks] = {m.d_m + c[kFoot][1], m.d_m + c[kCalf][1], m.d_m + m.c_m + c[kThigh][1],
                               m.d_m + m.c_m + m.b_m + c[kTrunk][1]};
  double sum = 0;
  for (int i = 0; i < kNumLinks; ++i) sum += m.mass_kg[i] * z[i];
  return sum / m.TotalMass();
}

nlohmann::json SpringSummaryJson(const MotionSummary& s) {
  return {{"engaged", s.spring_engaged},
          {"engage_time_s", s.spring_engaged ? nlohmann::json(s.engage_time_s) : nlohmann::json(nullptr)},
          {"rest_length_m", s.rest_length_m},
          {"peak_tension_N", s.peak_spring_tension_N},
          {"energy_stored_J", s.peak_spring_energy_J}};
}

nlohmann::json FlightsJson(const MotionSummary& s) {
  nlohmann::json a = nlohmann::json::array();
  for (const Flight& f : s.flights) {
    a.push_back({{"takeoff_time_s", f.takeoff_time_s},
                 {"duration_s", f.duration_s},
                 {"takeoff_vz_mps", f.takeoff_vz_mps},
                 {"kind", f.jump ? "jump" : (f.unweighting ? "unweighting" : "hop")}});
  }
  return a;
}

nlohmann::json TouchdownsJson(const MotionSummary& s) {
  nlohmann::json a = nlohmann::json::array();
  for (const Touchdown& t : s.touchdowns) {
    a.push_back({{"time_s", t.time_s},
                 {"point", t.point == 0 ? "heel" : "toe"},
                 {"kind", t.contact ? "touchdown" : "near miss"},
                 {"approach_speed_mps", t.approach_speed_mps},
                 {"after_jump", t.after_jump}});
  }
  return a;
}

MotionSummary Summarize(const FeasibilityLimits& lim, const RobotModel& model,
                        const Trajectory<double>& tr, bool describe) {
  MotionSummary s;
  Feasibility& f = s.feasibility;
  std::ostringstream os;
  // Records a broken rule: `amount` > 0 is how far, in units of its limit.
  auto violate = [&](double amount, auto&& sentence) {
    f.feasible = false;
    f.violation += amount;
    if (describe) {
      os.str("");
      sentence(os);
      f.violations.push_back(os.str());
    }
  };
  s.standing_com_height_m = StandingComHeight(model);
  s.simulated = tr.ok;
  s.error = tr.error;
  if (!tr.ok) violate(kFailedViolation, [&](std::ostream& o) { o << "simulation failed: " << tr.error; });
  // The series are complete up to the failed step.
  const int last_state = tr.ok ? tr.num_steps : std::max(tr.failed_step, 0);
  const int last_step = last_state;
  const double h = tr.dt_s;
  for (int k = 0; k < last_step; ++k) {
    for (int j = 0; j < 3; ++j) {
      s.peak_torque_Nm[j] = std::max(s.peak_torque_Nm[j], std::abs(tr.tau[k](j)));
    }
    s.peak_normal_force_N = std::max(s.peak_normal_force_N, (tr.impulse[k](0) + tr.impulse[k](2)) / h);
    if (tr.spring_engaged[k]) {
      const double T = tr.spring_tension[k];
      s.peak_spring_tension_N = std::max(s.peak_spring_tension_N, std::abs(T));
      if (model.spring.stiffness_N_per_m > 0) {
        s.peak_spring_energy_J =
            std::max(s.peak_spring_energy_J, T * T / (2 * model.spring.stiffness_N_per_m));
      }
    }
  }
  s.min_clearance_m = INFINITY;
  // Joint velocities on the continuous spline, not at the samples.
  s.peak_velocity_radps = tr.peak_velocity_radps;
  s.peak_velocity_time_s = tr.peak_velocity_time_s;
  for (int k = 0; k <= last_state; ++k) {
    f.max_penetration_m = std::max(f.max_penetration_m, -std::min(tr.gap[k](0), tr.gap[k](1)));
    const auto z = BodyPointHeights(model, tr.q[k]);
    for (int p = 0; p < 4; ++p) {
      if (z[p] < s.min_clearance_m) {
        s.min_clearance_m = z[p];
        s.min_clearance_point = kBodyPointNames[p];
        s.min_clearance_time_s = k * h;
      }
    }
  }

  // Flight phases: maximal runs of steps with both normal impulses zero.
  for (int k = 0; k < last_step;) {
    if (tr.impulse[k](0) != 0.0 || tr.impulse[k](2) != 0.0) {
      ++k;
      continue;
    }
    int end = k;
    while (end < last_step && tr.impulse[end](0) == 0.0 && tr.impulse[end](2) == 0.0) ++end;
    Flight fl;
    fl.takeoff_time_s = k * h;
    fl.duration_s = (end - k) * h;
    fl.takeoff_vz_mps = tr.com_vel[k](1);
    fl.unweighting = fl.takeoff_vz_mps <= 0.0;
    fl.jump = !fl.unweighting && fl.duration_s >= lim.min_flight_s - 1e-9;
    s.jumps += fl.jump;
    s.unweightings += fl.unweighting;
    if (fl.jump && s.takeoff_time_s < 0) s.takeoff_time_s = fl.takeoff_time_s;
    s.flights.push_back(fl);
    k = end;
  }

  // Touchdowns and near misses (MODEL.md §7). A heel or toe without an
  // impulse and less than touchdown_zone_m above the ground is *approaching*;
  // an approach ends when its impulse starts (a touchdown) or when it leaves
  // the zone (a near miss). Its speed is the fastest downward v_n over the
  // approach's steps and the touchdown step itself. The state at which a
  // point leaves the ground (its impulse ends there) is not a descent: its
  // velocity is the last contact step's, which the LCP closed at the
  // predicted configuration, so what it reads is the step's error (the toe
  // at the best-known broad jump's take-off: 2.2e-4 m/s down at h, 4.3e-7
  // at h/8, about h^3, zero in the limit). It counts as 0 (MODEL.md §7).
  int last_takeoff_step = -1;
  for (const Flight& fl : s.flights) {
    if (fl.jump) last_takeoff_step = static_cast<int>(std::lround(fl.takeoff_time_s / h));
  }
  for (int i = 0; i < 2; ++i) {
    const int n = 2 * i;  // impulse layout (heel n, heel t, toe n, toe t)
    double fastest = 0;   // of the approach under way, m/s
    int since = -1;       // its first step (-1: none under way)
    auto record = [&](int k, bool contact) {
      Touchdown td;
      td.time_s = k * h;
      td.point = i;
      td.contact = contact;
      td.approach_speed_mps = fastest;
      td.after_jump = last_takeoff_step >= 0 && k > last_takeoff_step;
      s.max_touchdown_speed_mps = std::max(s.max_touchdown_speed_mps, td.approach_speed_mps);
      s.touchdowns.push_back(td);
    };
    for (int k = 1; k < last_step; ++k) {
      const bool free = tr.impulse[k](n) == 0.0;
      const bool departure = free && tr.impulse[k - 1](n) != 0.0;
      const double down = departure ? 0.0 : std::max(0.0, -tr.contact_vel[k](i));
      if (free && tr.gap[k](i) < lim.touchdown_zone_m) {
        if (since < 0) since = k, fastest = 0;
        fastest = std::max(fastest, down);
      } else if (!free && tr.impulse[k - 1](n) == 0.0) {  // the impulse starts: a touchdown
        if (since < 0) fastest = 0;
        fastest = std::max(fastest, down);
        record(k, true);
        since = -1;
      } else if (since >= 0) {  // left the zone without touching
        if (fastest > 0) record(k, false);
        since = -1;
      }
    }
  }
  std::sort(s.touchdowns.begin(), s.touchdowns.end(),
            [](const Touchdown& a, const Touchdown& b) { return a.time_s < b.time_s; });

  s.spring_engaged = tr.engages;
  if (tr.engages) {
    s.engage_time_s = tr.engage_time_s;
    s.rest_length_m = tr.rest_length_m;
  }
  const int n = last_state;
  s.jump_height_m = tr.com[n](1) - s.standing_com_height_m;
  s.jump_distance_m = tr.com[n](0) - tr.com[0](0);
  s.performance = lim.broad ? s.jump_distance_m : s.jump_height_m;

  // MODEL.md §7. Each rule adds how far it is broken, relative to its limit.
  const Motors& motors = lim.motors;
  if (motors.IsBox()) {
    for (int j = 0; j < 3; ++j) f.torque_ratio = std::max(f.torque_ratio, s.peak_torque_Nm[j] / motors.torque_Nm[j]);
  }
  f.velocity_ratio =
      *std::max_element(s.peak_velocity_radps.begin(), s.peak_velocity_radps.end()) / lim.velocity_radps;
  f.final_trunk_angle_deg = tr.trunk_angle[n] * kRadToDeg;
  const char* names[3] = {"hip", "knee", "ankle"};
  const double vel_bound = lim.limit_slack * lim.velocity_radps;
  if (!motors.IsBox()) MotorRule(lim, tr, last_step, &f, violate);
  for (int j = 0; j < 3; ++j) {
    const double tau_bound = lim.limit_slack * motors.torque_Nm[j];
    if (motors.IsBox() && s.peak_torque_Nm[j] > tau_bound) {
      violate(s.peak_torque_Nm[j] / tau_bound - 1, [&](std::ostream& o) {
        o << names[j] << " torque " << s.peak_torque_Nm[j] << " N m exceeds 1.01 x " << motors.torque_Nm[j];
      });
    }
    if (s.peak_velocity_radps[j] > vel_bound) {
      violate(s.peak_velocity_radps[j] / vel_bound - 1, [&](std::ostream& o) {
        o << names[j] << " velocity " << s.peak_velocity_radps[j] << " rad/s (at t = "
          << s.peak_velocity_time_s[j] << " s, on the spline) exceeds 1.01 x " << lim.velocity_radps;
      });
    }
  }
  // The start posture stands (MODEL.md §2): with the foot flat, the COM
  // strictly between heel and toe. A resolved run's q_start always does; a
  // co-design candidate's leg may not.
  {
    const Vec6<double>& q0 = tr.q[0];
    const double x = FlatFootComOffset(model, {q0(3), q0(4), q0(5)});
    if (!OverFoot(model, x)) {
      const double out = std::max(-model.heel_m - x, x - model.toe_m);
      violate(out / (model.heel_m + model.toe_m) + 1e-6, [&](std::ostream& o) {
        o << "the start posture does not stand: its COM is " << x << " m from the ankle, outside the foot ("
          << 0.0 - model.heel_m << " to " << model.toe_m << " m)";
      });
    }
  }
  if (std::abs(f.final_trunk_angle_deg) > lim.trunk_angle_deg) {
    violate(std::abs(f.final_trunk_angle_deg) / lim.trunk_angle_deg - 1, [&](std::ostream& o) {
      o << "trunk angle at t_f " << f.final_trunk_angle_deg << " deg exceeds " << lim.trunk_angle_deg;
    });
  }
  if (f.max_penetration_m > lim.penetration_m) {
    violate(f.max_penetration_m / lim.penetration_m - 1, [&](std::ostream& o) {
      o << "penetration " << f.max_penetration_m * 1000 << " mm exceeds " << lim.penetration_m * 1000;
    });
  }
  const double min_z = lim.broad_min_height_ratio * s.standing_com_height_m;
  if (lim.broad && tr.com[n](1) < min_z) {
    violate(1 - tr.com[n](1) / min_z, [&](std::ostream& o) {
      o << "COM height at t_f " << tr.com[n](1) << " m is below 0.8 x standing "
        << s.standing_com_height_m;
    });
  }
  if (lim.jumps >= 0 && s.jumps != lim.jumps) {
    violate(std::abs(s.jumps - lim.jumps), [&](std::ostream& o) {
      o << s.jumps << " jump(s) (flights of >= " << lim.min_flight_s * 1000
        << " ms entered with upward COM velocity), expected exactly " << lim.jumps;
    });
  }
  const double touchdown_limit = lim.touchdown_speed_mps;  // m/s
  for (const Touchdown& td : s.touchdowns) {
    if (td.approach_speed_mps > touchdown_limit) {
      violate((td.approach_speed_mps - touchdown_limit) / kTouchdownScale_mps, [&](std::ostream& o) {
        o << (td.point == 0 ? "heel" : "toe")
          << (!td.contact ? " passes within " : td.after_jump ? " lands" : " touches down");
        if (!td.contact) o << lim.touchdown_zone_m * 1000 << " mm of the ground";
        o << " at " << td.time_s << " s moving down at " << td.approach_speed_mps
          << " m/s, over the limit " << touchdown_limit
          << " m/s (an impact" << (td.contact ? "" : " at a step a little finer or coarser")
          << ": its impulse reaches the motors as impulse/h)";
      });
    }
  }
  if (s.min_clearance_m < lim.body_clearance_m) {
    violate((lim.body_clearance_m - s.min_clearance_m) / kClearanceScale_m, [&](std::ostream& o) {
      o << s.min_clearance_point << " at " << s.min_clearance_m * 1000 << " mm (t = "
        << s.min_clearance_time_s << " s) is below the ground clearance "
        << lim.body_clearance_m * 1000 << " mm";
    });
  }
  return s;
}

}  // namespace jumpsweep
