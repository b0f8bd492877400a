// RobotModel: the constant description of the planar four-link leg of
// Lim, Babic & Park, "Optimal Jumps for Biarticular Legged Robots", Table I,
// with the conventions of MODEL.md §1-§3. Built once, shared read-only.
#pragma once

#include <array>
#include <string>

namespace jumpsweep {

// Link indices, bottom up.
enum Link { kFoot = 0, kCalf = 1, kThigh = 2, kTrunk = 3, kNumLinks = 4 };

enum class Variant { kConventional, kMonoarticular, kBiarticular };
enum class SpringGeometry { kPulley, kAttachment };
enum class SpringLaw { kTension, kLinear };

const char* VariantName(Variant v);
const char* GeometryName(SpringGeometry g);
const char* LawName(SpringLaw l);

// Link masses in kg: trunk, thigh, calf, foot (the order of Table VI).
struct MassSet {
  double trunk_kg = 2.031, thigh_kg = 1.033, calf_kg = 0.963, foot_kg = 0.399;
};

// Joint-angle limits (Table II), rad, in the order (hip, knee, ankle). The
// knee bends one way only: q_knee <= 0 (MODEL.md §1). Every joint angle a run
// gives or a search proposes lies in [kJointLower, kJointUpper].
inline constexpr std::array<double, 3> kJointLower{-3.14159265358979323846,
                                                   -3.14159265358979323846,
                                                   -3.14159265358979323846};
inline constexpr std::array<double, 3> kJointUpper{3.14159265358979323846, 0.0,
                                                   3.14159265358979323846};
inline constexpr const char* kJointNames[3] = {"hip", "knee", "ankle"};

// Table VI by name: "paper", "I", ..., "V". Throws std::invalid_argument otherwise.
MassSet MassSetByName(const std::string& name);

struct SpringParams {
  double stiffness_N_per_m = 10000.0;     // k
  double activation_angle_rad = -1.5707963267948966;  // theta0, knee angle
  SpringGeometry geometry = SpringGeometry::kPulley;
  SpringLaw law = SpringLaw::kTension;
  double r_knee_m = 0.030;   // pulley moment arm at the knee
  double r_ankle_m = 0.030;  // pulley moment arm at the ankle
};

// How a link's rotational inertia follows its mass and length.
//   kPaper: Table I's inertia scaled as I = I_paper (m / m_paper) (L / L_paper)^2
//           (the paper's robot at Table I's lengths; the foot's L is heel + toe);
//   kRod:   a uniform rod about its middle, I = m L^2 / 12 (the foot a uniform
//           plate, I = m (L^2 + d^2) / 12 with d the ankle height).
// By default each link's COM is at its middle (the foot's halfway between
// the ankle and the sole, midway between heel and toe); LegGeometry's
// com_fraction and inertia_kgm2 set them per link.
enum class InertiaRule { kPaper, kRod };

// The leg's dimensions, m (defaults: Table I). The heel and the toe are
// the sole's contact points, `heel_m` behind and `toe_m` ahead of the
// point below the ankle.
struct LegGeometry {
  double trunk_m = 0.370, thigh_m = 0.254, calf_m = 0.255;
  double ankle_height_m = 0.0935;
  double heel_m = 0.100, toe_m = 0.100;
  double spring_offset_m = 0.030;  // attachment geometry: the spring's points behind the joints
  InertiaRule inertia = InertiaRule::kPaper;
  // Per link (indexed by Link): the COM's place along the link as a
  // fraction of its length from its lower joint (the foot's: of the ankle
  // height, below the ankle), and the inertia about the COM, kg m^2, where
  // 0 takes `inertia`'s rule.
  std::array<double, kNumLinks> com_fraction{0.5, 0.5, 0.5, 0.5};
  std::array<double, kNumLinks> inertia_kgm2{};
};

struct RobotModel {
  // Dimensions (Table I by default; LegGeometry), m.
  double a_m = 0.370;    // trunk length
  double b_m = 0.254;    // thigh length
  double c_m = 0.255;    // calf length
  double d_m = 0.0935;   // ankle height above the sole
  double heel_m = 0.100;  // heel behind the ankle, along the sole
  double toe_m = 0.100;   // toe ahead of the ankle (Table I: foot length heel + toe = 0.200)
  double f_m = 0.030;    // spring attachment offset behind the joints
  double gravity_mps2 = 9.81;

  // Per link (indexed by Link): mass kg, rotational inertia about the COM
  // kg m^2, and COM position in the link frame (x, z), m.
  std::array<double, kNumLinks> mass_kg{};
  std::array<double, kNumLinks> inertia_kgm2{};
  std::array<std::array<double, 2>, kNumLinks> com_local_m{};

  Variant variant = Variant::kBiarticular;
  SpringParams spring;
  // Each motor's rotor inertia reflected through its gear, I_r = N^2 I_rotor
  // (hip, knee, ankle), kg m^2: it adds to the joint's diagonal of M_aa (an
  // armature), so a prescribed motion's motor torque gains I_r qddot_j.
  std::array<double, 3> rotor_inertia_kgm2{};

  double TotalMass() const;
  bool HasSpring() const { return variant != Variant::kConventional; }
  bool HasRotorInertia() const {
    return rotor_inertia_kgm2[0] != 0 || rotor_inertia_kgm2[1] != 0 || rotor_inertia_kgm2[2] != 0;
  }
};

// The leg `geometry` (default: Table I) with the given masses; inertias by
// geometry.inertia (kPaper at Table I's lengths: I' = I m'/m).
RobotModel MakeRobotModel(const MassSet& masses, Variant variant, const SpringParams& spring,
                          const LegGeometry& geometry = {});

// The COM's horizontal position relative to the ankle (m, positive toward
// the toe) with the foot flat and the joints at `q` (hip, knee, ankle, rad):
// the posture is statically stable on both contacts iff OverFoot(model, x).
double FlatFootComOffset(const RobotModel& model, const std::array<double, 3>& q);
inline bool OverFoot(const RobotModel& m, double x) { return x > -m.heel_m && x < m.toe_m; }

}  // namespace jumpsweep
