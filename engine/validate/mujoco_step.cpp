// The MuJoCo replay's time step (mujoco_replay.h, ReplayInMujoco).
//
// The explicit servo is stable only below a step set by its gains and the
// smallest effective joint inertia, which depends on the masses and the
// posture (kv ts / I < 2 for the damping term, ts < 2 sqrt(I / kp) for the
// stiffness): at 2e4 N m/rad, 20 N m s/rad it is unstable at 0.2-0.5 ms on
// the paper's masses, and the light shank of mass set II needs 50 us. Below
// that bound the outcome still depends on the step (the servo and the soft
// contact are integrated at first order), so a replay is repeated with the
// step halved until J_perf changes by less than step_tolerance_m.
#include <cmath>
#include <sstream>

#include "engine/validate/mujoco_replay.h"

namespace jumpsweep::validate {
namespace {

bool Unstable(const MujocoReplay& r) { return !r.ok && r.error.find("bad q") != std::string::npos; }

}  // namespace

MujocoReplay ReplayInMujoco(const RunSpec& spec, const std::vector<double>& free,
                            const MujocoSettings& settings) {
  const double h = spec.sim.dt_s;
  MujocoSettings s = settings;
  // Steps are h / substeps; a halving doubles the substeps, so every step
  // tried lies on jumpsweep's grid and is exactly half the one before.
  int substeps = static_cast<int>(std::ceil(h / settings.max_timestep_s - 1e-9));
  int halvings = 0;
  const auto replay = [&] {
    s.max_timestep_s = h / substeps;
    MujocoReplay r = internal::ReplayOnce(spec, free, s);
    r.halvings = halvings;
    r.step_change_m = NAN;
    return r;
  };
  const auto halve = [&] {
    substeps *= 2;
    ++halvings;
  };

  MujocoReplay coarse = replay();
  while (Unstable(coarse) && halvings < settings.max_halvings) {
    halve();
    coarse = replay();
  }
  if (!coarse.ok) return coarse;
  for (;;) {
    if (halvings >= settings.max_halvings) {
      std::ostringstream o;
      o << "MuJoCo's step did not converge in " << settings.max_halvings << " halvings: at "
        << coarse.timestep_s * 1e6 << " us ";
      if (std::isnan(coarse.step_change_m)) {
        o << "no halving was left to compare J_perf with";
      } else {
        o << "J_perf changed by " << coarse.step_change_m * 1000 << " mm from the step before";
      }
      o << " (tolerance " << settings.step_tolerance_m * 1000 << " mm)";
      coarse.ok = false;
      coarse.error = o.str();
      return coarse;
    }
    halve();
    MujocoReplay fine = replay();
    if (!fine.ok) return fine;
    fine.step_change_m = std::abs(fine.performance_m - coarse.performance_m);
    if (fine.step_change_m < settings.step_tolerance_m) return fine;
    coarse = std::move(fine);
  }
}

}  // namespace jumpsweep::validate
