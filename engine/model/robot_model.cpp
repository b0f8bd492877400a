#include "engine/model/robot_model.h"

#include <cmath>
#include <stdexcept>

namespace jumpsweep {

const char* VariantName(Variant v) {
  switch (v) {
    case Variant::kConventional: return "conventional";
    case Variant::kMonoarticular: return "monoarticular";
    case Variant::kBiarticular: return "biarticular";
  }
  return "?";
}
const char* GeometryName(SpringGeometry g) {
  return g == SpringGeometry::kPulley ? "pulley" : "attachment";
}
const char* LawName(SpringLaw l) { return l == SpringLaw::kTension ? "tension" : "linear"; }

MassSet MassSetByName(const std::string& name) {
  if (name == "paper") return {2.031, 1.033, 0.963, 0.399};
  if (name == "I") return {2.0, 1.0, 1.0, 0.4};
  if (name == "II") return {3.0, 0.5, 0.5, 0.4};
  if (name == "III") return {1.1, 1.1, 1.1, 1.1};
  if (name == "IV") return {0.4, 1.0, 1.0, 2.0};
  if (name == "V") return {2.0, 0.6, 0.4, 1.4};
  throw std::invalid_argument("unknown mass set '" + name +
                              "' (expected paper, I, II, III, IV or V)");
}

double RobotModel::TotalMass() const {
  double m = 0;
  for (double mi : mass_kg) m += mi;
  return m;
}

RobotModel MakeRobotModel(const MassSet& masses, Variant variant, const SpringParams& spring,
                          const LegGeometry& g) {
  RobotModel model;
  model.a_m = g.trunk_m;
  model.b_m = g.thigh_m;
  model.c_m = g.calf_m;
  model.d_m = g.ankle_height_m;
  model.heel_m = g.heel_m;
  model.toe_m = g.toe_m;
  model.f_m = g.spring_offset_m;
  // Table I masses, inertias (kg mm^2 / 1e6) and lengths of the paper's robot.
  const std::array<double, kNumLinks> paper_mass{0.399, 0.963, 1.033, 2.031};
  const std::array<double, kNumLinks> paper_inertia{1.057e-3, 7.487e-3, 7.440e-3, 20.366e-3};
  const std::array<double, kNumLinks> paper_length{0.200, 0.255, 0.254, 0.370};
  const std::array<double, kNumLinks> length{g.heel_m + g.toe_m, g.calf_m, g.thigh_m, g.trunk_m};
  model.mass_kg = {masses.foot_kg, masses.calf_kg, masses.thigh_kg, masses.trunk_kg};
  for (int i = 0; i < kNumLinks; ++i) {
    if (g.inertia_kgm2[i] > 0) {
      model.inertia_kgm2[i] = g.inertia_kgm2[i];
    } else if (g.inertia == InertiaRule::kPaper) {
      const double r = length[i] / paper_length[i];  // 1 at Table I's lengths: I' = I m'/m exactly
      model.inertia_kgm2[i] = paper_inertia[i] * model.mass_kg[i] / paper_mass[i] * (r * r);
    } else {
      const double extra = i == kFoot ? g.ankle_height_m * g.ankle_height_m : 0.0;
      model.inertia_kgm2[i] = model.mass_kg[i] * (length[i] * length[i] + extra) / 12.0;
    }
  }
  // COMs: a fraction along the link (default mid-link); the foot's that
  // fraction of the ankle height below the ankle, midway between heel and toe.
  // (A fraction of 0.5 gives x / 2 exactly, the mid-link values bit for bit.)
  const auto& f = g.com_fraction;
  model.com_local_m[kFoot] = {(g.toe_m - g.heel_m) / 2, -model.d_m * f[kFoot]};
  model.com_local_m[kCalf] = {0.0, model.c_m * f[kCalf]};
  model.com_local_m[kThigh] = {0.0, model.b_m * f[kThigh]};
  model.com_local_m[kTrunk] = {0.0, model.a_m * f[kTrunk]};
  model.variant = variant;
  model.spring = spring;
  return model;
}

double FlatFootComOffset(const RobotModel& m, const std::array<double, 3>& q) {
  // Link angles with the foot flat (alpha_foot = 0), MODEL.md §1: a point r
  // of a link at angle alpha is at R(alpha) r, R(alpha) (x, z) =
  // (cos x - sin z, sin x + cos z).
  const double a_calf = -q[2], a_thigh = a_calf - q[1], a_trunk = a_thigh - q[0];
  const auto x_of = [](double alpha, const std::array<double, 2>& r) {
    return std::cos(alpha) * r[0] - std::sin(alpha) * r[1];
  };
  const double knee = x_of(a_calf, {0.0, m.c_m}), hip = knee + x_of(a_thigh, {0.0, m.b_m});
  const double x[kNumLinks] = {m.com_local_m[kFoot][0], x_of(a_calf, m.com_local_m[kCalf]),
                               knee + x_of(a_thigh, m.com_local_m[kThigh]),
                               hip + x_of(a_trunk, m.com_local_m[kTrunk])};
  double sum = 0;
  for (int i = 0; i < kNumLinks; ++i) sum += m.mass_kg[i] * x[i];
  return sum / m.TotalMass();
}

}  // namespace jumpsweep
