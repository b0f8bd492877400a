#include "engine/validate/mujoco_model.h"

#include "engine/dynamics/types.h"

#include <mujoco/mujoco.h>

#include <cstring>
#include <iomanip>
#include <sstream>

namespace jumpsweep::validate {
namespace {

// MuJoCo reports warnings through a global hook; keep the last one (the
// replay is judged by the warning counters in mjData) instead of printing.
thread_local std::string last_warning;
void KeepWarning(const char* msg) { last_warning = msg ? msg : ""; }

const char* const kWarningNames[mjNWARNING] = {
    "near-singular inertia", "contact list full", "constraint list full", "visual geoms full",
    "bad qpos",              "bad qvel",          "bad qacc",             "bad ctrl"};

}  // namespace

void MjModelDeleter::operator()(mjModel_* m) const { mj_deleteModel(m); }
void MjDataDeleter::operator()(mjData_* d) const { mj_deleteData(d); }

void KeepMujocoWarnings() {
  mju_user_warning = KeepWarning;
  last_warning.clear();
}

std::string FirstWarning(const mjData_* d) {
  for (int w = 0; w < mjNWARNING; ++w) {
    if (d->warning[w].number > 0) {
      return std::string("MuJoCo warning: ") + kWarningNames[w] + " (" + last_warning + ")";
    }
  }
  return "";
}

MjModelPtr LoadMjcf(const std::string& xml, std::string* error) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "leg.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    *error = "MuJoCo: cannot create the in-memory model file";
    return nullptr;
  }
  const int i = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char err[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), err, sizeof(err));
  mj_deleteVFS(vfs.get());
  if (!m) *error = std::string("MuJoCo: ") + err;
  return MjModelPtr(m);
}

std::string MakeMjcf(const RobotModel& model, double friction, double timestep_s,
                     const MujocoSettings& s) {
  std::ostringstream o;
  o << std::setprecision(17);
  const double r = s.contact_radius_m;
  // One link's inertial: COM (x, 0, z) in the link frame, I_yy = I about the COM.
  const auto inertial = [&](int link) {
    const double I = model.inertia_kgm2[link];
    o << "<inertial pos=\"" << model.com_local_m[link][0] << " 0 " << model.com_local_m[link][1]
      << "\" mass=\"" << model.mass_kg[link] << "\" diaginertia=\"" << I << " " << I << " " << I
      << "\"/>\n";
  };
  // The motor's reflected rotor inertia: MuJoCo's joint armature, which adds
  // to the joint's diagonal of the joint-space inertia, as in the engine.
  const auto armature = [&](int joint) {
    const double I_r = model.rotor_inertia_kgm2[joint];
    std::ostringstream a;
    a << std::setprecision(17);
    if (I_r != 0) a << " armature=\"" << I_r << "\"";
    return a.str();
  };
  o << "<mujoco model=\"jumpsweep_leg\">\n"
    << "<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
    << "<option timestep=\"" << timestep_s << "\" gravity=\"0 0 " << -model.gravity_mps2
    << "\" integrator=\"Euler\" cone=\"pyramidal\" iterations=\"200\" tolerance=\"1e-12\"/>\n"
    << "<default><geom contype=\"0\" conaffinity=\"0\" condim=\"3\" friction=\"" << friction
    << " 0 0\" solref=\"" << s.contact_timeconst_s << " " << s.contact_dampratio
    << "\" solimp=\"0.9 0.95 0.001\"/>"
    << "<joint limited=\"false\" damping=\"0\" armature=\"0\"/></default>\n"
    << "<worldbody>\n"
    << "<geom name=\"floor\" type=\"plane\" size=\"10 10 0.1\" contype=\"1\" conaffinity=\"1\"/>\n"
    // The foot: the floating base, angle counter-clockwise in (x, z) = about -y.
    << "<body name=\"foot\" pos=\"0 0 0\">\n"
    << "<joint name=\"base_x\" type=\"slide\" axis=\"1 0 0\"/>\n"
    << "<joint name=\"base_z\" type=\"slide\" axis=\"0 0 1\"/>\n"
    << "<joint name=\"base_rot\" type=\"hinge\" axis=\"0 -1 0\"/>\n";
  inertial(kFoot);
  // Heel and toe: spheres whose lowest points are (-heel, -d), (toe, -d) in the foot frame.
  o << "<geom name=\"heel\" type=\"sphere\" size=\"" << r << "\" pos=\"" << -model.heel_m << " 0 "
    << -model.d_m + r << "\" contype=\"1\" conaffinity=\"1\"/>\n"
    << "<geom name=\"toe\" type=\"sphere\" size=\"" << r << "\" pos=\"" << model.toe_m << " 0 "
    << -model.d_m + r << "\" contype=\"1\" conaffinity=\"1\"/>\n"
    // Hinges about +y: the hinge angle is the MODEL.md joint angle.
    << "<body name=\"calf\" pos=\"0 0 0\">\n<joint name=\"ankle\" type=\"hinge\" axis=\"0 1 0\""
    << armature(kAnkle) << "/>\n";
  inertial(kCalf);
  o << "<body name=\"thigh\" pos=\"0 0 " << model.c_m
    << "\">\n<joint name=\"knee\" type=\"hinge\" axis=\"0 1 0\"" << armature(kKnee)
    << "/>\n";
  inertial(kThigh);
  o << "<body name=\"trunk\" pos=\"0 0 " << model.b_m
    << "\">\n<joint name=\"hip\" type=\"hinge\" axis=\"0 1 0\"" << armature(kHip)
    << "/>\n";
  inertial(kTrunk);
  o << "</body>\n</body>\n</body>\n</body>\n</worldbody>\n<actuator>\n";
  // Servos: force = kp ctrl - kp q - kv qdot, with ctrl = q_ref + (kv/kp) qdot_ref.
  // A force-limited servo's range is set by the replay (the motor's range
  // may depend on the joint's state); +-1 N m here is a placeholder.
  for (const char* j : {"hip", "knee", "ankle"}) {
    o << "<general name=\"" << j << "\" joint=\"" << j << "\" gainprm=\"" << s.kp_Nm_per_rad
      << "\" biastype=\"affine\" biasprm=\"0 " << -s.kp_Nm_per_rad << " " << -s.kv_Nms_per_rad
      << "\"";
    if (s.torque_limited) o << " forcelimited=\"true\" forcerange=\"-1 1\"";
    o << "/>\n";
  }
  o << "</actuator>\n</mujoco>\n";
  return o.str();
}

}  // namespace jumpsweep::validate
