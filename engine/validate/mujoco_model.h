// The leg as a MuJoCo model (MJCF), generated from a run's RobotModel
// (MODEL.md §2, §11).
//
// The foot is the root body on a planar base (slide x, slide z, hinge about
// -y, so that angles are counter-clockwise in (x, z) as in MODEL.md §1);
// calf, thigh and trunk hang off it by hinges about +y, so each hinge angle
// is the MODEL.md joint angle (q_ankle = alpha_foot - alpha_calf, ...).
// Each link's inertial is its mass, its COM from Table I and its rotational
// inertia about the y axis (the other two principal moments are set equal;
// motion is planar so they never act). Heel and toe are small spheres whose
// lowest point is the contact point (-+e/2, -d) of the foot; only they
// collide, and only with the floor plane (no self-collision, as in
// jumpsweep). Each active joint has a servo (a general actuator, affine
// bias): force = kp ctrl - kp q - kv qdot, force-limited when the settings
// ask for it (MuJoCo then clamps the force to actuator_forcerange, which the
// replay may update between steps).
#pragma once

#include <memory>
#include <string>

#include "engine/model/robot_model.h"
#include "engine/validate/mujoco_settings.h"

struct mjModel_;
struct mjData_;

namespace jumpsweep::validate {

// The MJCF text of the leg for `model` (friction mu, step timestep_s).
std::string MakeMjcf(const RobotModel& model, double friction, double timestep_s,
                     const MujocoSettings& settings);

struct MjModelDeleter {
  void operator()(mjModel_* m) const;
};
struct MjDataDeleter {
  void operator()(mjData_* d) const;
};
using MjModelPtr = std::unique_ptr<mjModel_, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData_, MjDataDeleter>;

// Compiles MJCF text (through MuJoCo's in-memory file system); nullptr and
// `error` set when MuJoCo refuses it.
MjModelPtr LoadMjcf(const std::string& xml, std::string* error);

// Routes MuJoCo's warnings (a global hook) to this thread's last-warning
// text instead of stdout; FirstWarning names the first warning MuJoCo
// counted in `d` ("" if none).
void KeepMujocoWarnings();
std::string FirstWarning(const mjData_* d);

}  // namespace jumpsweep::validate
