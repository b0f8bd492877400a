#include "engine/spec/run_keys.h"

#include <algorithm>
#include <sstream>
#include <utility>

#include "engine/common/check.h"
#include "engine/spec/design.h"
#include "engine/spec/robust.h"
#include "engine/spec/run_spec.h"

namespace jumpsweep {
namespace {

using nlohmann::json;
constexpr double kPi = 3.14159265358979323846;

struct Range {
  double min = -INFINITY, max = INFINITY;
  bool min_exclusive = false;
};

// `field` is a generic lambda returning a reference to the key's member,
// [](auto& s) -> auto& { return s.sim.dt_s; }, so that one accessor serves
// the getter (const RunSpec&) and the setter (RunSpec&).
template <typename Field>
RunKeyDef Number(const char* name, const char* unit, Range r, const char* doc, Field field) {
  RunKeyDef d;
  d.name = name, d.type = KeyType::kNumber, d.unit = unit, d.doc = doc;
  d.min = r.min, d.max = r.max, d.min_exclusive = r.min_exclusive;
  d.get = [field](const RunSpec& s) { return json(field(s)); };
  d.set = [field](const json& v, RunSpec* s) { field(*s) = v.get<double>(); };
  return d;
}

template <typename Field>
RunKeyDef Integer(const char* name, Range r, const char* doc, Field field) {
  RunKeyDef d = Number(name, "", r, doc, field);
  d.type = KeyType::kInteger;
  d.get = [field](const RunSpec& s) { return json(field(s)); };
  d.set = [field](const json& v, RunSpec* s) { field(*s) = static_cast<int>(v.get<double>()); };
  return d;
}

// A choice between named enum values.
template <typename E, typename Field>
RunKeyDef Choice(const char* name, std::vector<std::pair<std::string, E>> names, const char* doc,
                 Field field) {
  RunKeyDef d;
  d.name = name, d.type = KeyType::kChoice, d.doc = doc;
  for (const auto& [n, e] : names) d.choices.push_back(n);
  d.get = [field, names, name = std::string(name)](const RunSpec& s) {
    for (const auto& [n, e] : names) {
      if (e == field(s)) return json(n);
    }
    JS_CHECK(false, "key '" + name + "' has an enum value without a name");
    return json(nullptr);
  };
  d.set = [field, names](const json& v, RunSpec* s) {
    for (const auto& [n, e] : names) {
      if (n == v.get<std::string>()) field(*s) = e;
    }
  };
  return d;
}

template <typename Field>
RunKeyDef Joints(const char* name, const char* doc, Field field) {
  RunKeyDef d;
  d.name = name, d.type = KeyType::kJoints, d.unit = "rad", d.doc = doc;
  d.get = [field](const RunSpec& s) { return json(field(s)); };
  d.set = [field](const json& v, RunSpec* s) {
    field(*s) = {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
  };
  return d;
}

// A value per joint (hip, knee, ankle): one number for all three, or an
// array of three. The canonical JSON writes one number when all three are
// equal, so a scalar key that becomes per-joint keeps its run keys.
template <typename Field>
RunKeyDef PerJoint(const char* name, const char* unit, Range r, const char* doc, Field field) {
  RunKeyDef d;
  d.name = name, d.type = KeyType::kPerJoint, d.unit = unit, d.doc = doc;
  d.min = r.min, d.max = r.max, d.min_exclusive = r.min_exclusive;
  d.get = [field](const RunSpec& s) {
    const std::array<double, 3>& a = field(s);
    if (a[0] == a[1] && a[1] == a[2]) return json(a[0]);
    return json(a);
  };
  d.set = [field](const json& v, RunSpec* s) {
    std::array<double, 3>& a = field(*s);
    for (int j = 0; j < 3; ++j) a[j] = v.is_array() ? v[j].get<double>() : v.get<double>();
  };
  return d;
}

// A key added later, off by default: left out of the canonical JSON while
// at its default, so that every earlier run key stays what it was.
// A key's role by its name (KeyRole): the motion group unless named here.
KeyRole RoleOf(const std::string& name) {
  const auto prefix = [&](const char* p) { return name.rfind(p, 0) == 0; };
  if (name == "robot" || prefix("spring.") || name == "design" || name == "robust") return KeyRole::kCell;
  if (name == "seed") return KeyRole::kSeed;
  if (name == "starts" || name == "spline.free_points" || prefix("weights.") || prefix("solver.") ||
      prefix("search.")) {
    return KeyRole::kSearch;
  }
  return KeyRole::kMotion;
}

RunKeyDef OmittedAtDefault(RunKeyDef d) {
  d.omit_when_default = true;
  return d;
}

std::vector<RunKeyDef> MakeTable() {
  const Range weight{0.0, 1e9};
  const Range tolerance{0.0, 1.0, true};
  std::vector<RunKeyDef> t;
  RunKeyDef task = Choice<Task>("task", {{"vertical", Task::kVertical}, {"broad", Task::kBroad}},
                                "the jump: highest vertical (J = z_com(t_f) - z_stand) or longest broad "
                                "(J = x_com(t_f) - x_com(0))",
                                [](auto& s) -> auto& { return s.task; });
  task.set = [set = task.set](const json& v, RunSpec* s) {
    set(v, s);
    s->limits.broad = s->task == Task::kBroad;  // the broad jump's rule on z_com(t_f)
  };
  t.push_back(task);
  t.push_back(Choice<Variant>("robot",
                              {{"conventional", Variant::kConventional},
                               {"monoarticular", Variant::kMonoarticular},
                               {"biarticular", Variant::kBiarticular}},
                              "no spring, a knee-only spring, or the knee-ankle spring",
                              [](auto& s) -> auto& { return s.robot; }));
  t.push_back(Number("spring.stiffness", "N/m", {0.0}, "spring stiffness k",
                     [](auto& s) -> auto& { return s.spring.stiffness_N_per_m; }));
  RunKeyDef angle = Number("spring.activation_angle_deg", "deg", {-180.0, 0.0},
                           "knee angle theta0 at which the spring engages",
                           [](auto& s) -> auto& { return s.activation_angle_deg; });
  angle.set = [](const json& v, RunSpec* s) {
    s->activation_angle_deg = v.get<double>();
    s->spring.activation_angle_rad = s->activation_angle_deg * kPi / 180.0;
  };
  t.push_back(angle);
  t.push_back(Choice<SpringGeometry>(
      "spring.geometry", {{"pulley", SpringGeometry::kPulley}, {"attachment", SpringGeometry::kAttachment}},
      "spring length: pulleys of radius r_knee, r_ankle, or straight between attachment points",
      [](auto& s) -> auto& { return s.spring.geometry; }));
  t.push_back(Choice<SpringLaw>("spring.law",
                                {{"tension", SpringLaw::kTension}, {"linear", SpringLaw::kLinear}},
                                "force law: tension only (a cable), or linear both ways",
                                [](auto& s) -> auto& { return s.spring.law; }));
  t.push_back(Number("spring.r_knee", "m", {0.0, 1.0}, "pulley moment arm at the knee",
                     [](auto& s) -> auto& { return s.spring.r_knee_m; }));
  t.push_back(Number("spring.r_ankle", "m", {0.0, 1.0}, "pulley moment arm at the ankle",
                     [](auto& s) -> auto& { return s.spring.r_ankle_m; }));

  RunKeyDef masses;
  masses.name = "masses", masses.type = KeyType::kMasses, masses.unit = "kg";
  masses.doc = "link masses: a set of Table VI (paper, I..V) or {trunk, thigh, calf, foot}";
  masses.get = [](const RunSpec& s) {
    if (!s.masses_name.empty()) return json(s.masses_name);
    return json{{"trunk", s.masses.trunk_kg}, {"thigh", s.masses.thigh_kg},
                {"calf", s.masses.calf_kg}, {"foot", s.masses.foot_kg}};
  };
  masses.set = [](const json& v, RunSpec* s) {
    if (v.is_string()) {
      s->masses_name = v.get<std::string>();
      s->masses = MassSetByName(s->masses_name);
    } else {
      s->masses_name = "";
      s->masses = {v["trunk"].get<double>(), v["thigh"].get<double>(), v["calf"].get<double>(),
                   v["foot"].get<double>()};
    }
  };
  t.push_back(masses);

  RunKeyDef t_final = Number("t_final", "s", {0.0, 10.0, true}, "motion duration t_f",
                             [](auto& s) -> auto& { return s.sim.t_final_s; });
  t_final.default_doc = "0.5 (vertical), 0.8 (broad)";
  t_final.set = [](const json& v, RunSpec* s) {
    s->sim.t_final_s = v.is_null() ? (s->task == Task::kBroad ? 0.8 : 0.5) : v.get<double>();
  };
  t.push_back(t_final);
  t.push_back(Number("dt", "s", {0.0, 0.1, true}, "time step h (t_final must be a multiple)",
                     [](auto& s) -> auto& { return s.sim.dt_s; }));
  t.push_back(Number("friction", "", {0.0, 10.0}, "Coulomb friction coefficient mu",
                     [](auto& s) -> auto& { return s.sim.friction; }));
  t.push_back(Joints("q_start", "joint angles (hip, knee, ankle) at t = 0",
                     [](auto& s) -> auto& { return s.sim.q_start; }));
  t.push_back(Joints("q_final", "joint angles (hip, knee, ankle) at t_f",
                     [](auto& s) -> auto& { return s.sim.q_final; }));
  // The leg's geometry (MODEL.md §1, Table I by default): added later, so
  // each is left out of the canonical JSON at its default.
  t.push_back(OmittedAtDefault(Number("leg.trunk", "m", {0.0, 5.0, true}, "trunk length a (hip to trunk top)",
                                      [](auto& s) -> auto& { return s.leg.trunk_m; })));
  t.push_back(OmittedAtDefault(Number("leg.thigh", "m", {0.0, 5.0, true}, "thigh length b (knee to hip)",
                                      [](auto& s) -> auto& { return s.leg.thigh_m; })));
  t.push_back(OmittedAtDefault(Number("leg.calf", "m", {0.0, 5.0, true}, "calf length c (ankle to knee)",
                                      [](auto& s) -> auto& { return s.leg.calf_m; })));
  t.push_back(OmittedAtDefault(Number("leg.ankle_height", "m", {0.0, 1.0, true},
                                      "ankle height d above the sole",
                                      [](auto& s) -> auto& { return s.leg.ankle_height_m; })));
  t.push_back(OmittedAtDefault(Number("leg.heel", "m", {0.0, 1.0},
                                      "heel contact point behind the ankle, along the sole",
                                      [](auto& s) -> auto& { return s.leg.heel_m; })));
  t.push_back(OmittedAtDefault(Number("leg.toe", "m", {0.0, 1.0, true},
                                      "toe contact point ahead of the ankle, along the sole (foot "
                                      "length = leg.heel + leg.toe)",
                                      [](auto& s) -> auto& { return s.leg.toe_m; })));
  t.push_back(OmittedAtDefault(Number("leg.spring_offset", "m", {0.0, 0.5},
                                      "spring.geometry = attachment: the spring's points this far "
                                      "behind the knee (or calf top) and the ankle",
                                      [](auto& s) -> auto& { return s.leg.spring_offset_m; })));
  t.push_back(OmittedAtDefault(Choice<InertiaRule>(
      "leg.inertia", {{"paper", InertiaRule::kPaper}, {"rod", InertiaRule::kRod}},
      "link inertias: Table I's scaled as I (m / m_paper) (L / L_paper)^2, or uniform rods m L^2 / "
      "12 (the foot a plate, m (L^2 + d^2) / 12); COMs mid-link either way",
      [](auto& s) -> auto& { return s.leg.inertia; })));
  {
    // Per link: the COM's place and the inertia (docs/leg.md). Indexed by Link.
    static const char* const com_names[kNumLinks] = {"leg.com_foot", "leg.com_calf", "leg.com_thigh", "leg.com_trunk"};
    static const char* const inertia_names[kNumLinks] = {"leg.inertia_foot", "leg.inertia_calf", "leg.inertia_thigh",
                                                         "leg.inertia_trunk"};
    static const char* const com_docs[kNumLinks] = {
        "the foot's COM below the ankle, as a fraction of the ankle height",
        "the calf's COM above the ankle, as a fraction of its length",
        "the thigh's COM above the knee, as a fraction of its length",
        "the trunk's COM above the hip, as a fraction of its length"};
    for (int l = 0; l < kNumLinks; ++l) {
      t.push_back(OmittedAtDefault(Number(com_names[l], "", {0.0, 1.0}, com_docs[l],
                                          [l](auto& s) -> auto& { return s.leg.com_fraction[l]; })));
    }
    for (int l = 0; l < kNumLinks; ++l) {
      t.push_back(OmittedAtDefault(Number(inertia_names[l], "kg m^2", {0.0, 100.0},
                                          "the link's inertia about its COM (0: by leg.inertia)",
                                          [l](auto& s) -> auto& { return s.leg.inertia_kgm2[l]; })));
    }
  }
  t.push_back(OmittedAtDefault(Choice<bool>(
      "leg.start", {{"given", false}, {"stable-squat", true}},
      "the start posture: q_start as given, or q_start's knee and ankle with the hip angle that "
      "puts the COM where Table I's squat has it along the foot, 86.9 % of the way from heel to toe "
      "(a leg's own stable squat)",
      [](auto& s) -> auto& { return s.stable_squat; })));
  t.push_back(OmittedAtDefault(Choice<MotorModel>(
      "limits.motor", {{"box", MotorModel::kBox}, {"linear", MotorModel::kLinear}},
      "the motors' torque bound: |tau| <= limits.torque at any speed (the paper's box), or the "
      "torque-speed line tau_s (1 - |qdot| / limits.no_load_speed) when driving and tau_s when "
      "braking",
      [](auto& s) -> auto& { return s.limits.motors.model; })));
  t.push_back(PerJoint("limits.torque", "N m", {0.0, 1e6, true},
                       "motor torque limit tau_max (box), the stall torque tau_s (linear); one "
                       "number or [hip, knee, ankle]",
                       [](auto& s) -> auto& { return s.limits.motors.torque_Nm; }));
  t.push_back(OmittedAtDefault(PerJoint(
      "limits.no_load_speed", "rad/s", {0.0, 1e6, true},
      "linear motor: the joint speed omega_0 at which the line's driving torque reaches zero "
      "(unused by the box); one number or [hip, knee, ankle]",
      [](auto& s) -> auto& { return s.limits.motors.no_load_speed_radps; })));
  t.push_back(OmittedAtDefault(PerJoint(
      "limits.power", "W", {0.0, 1e9},
      "peak mechanical power when driving, |tau qdot| <= this (0: none); one number or [hip, "
      "knee, ankle]",
      [](auto& s) -> auto& { return s.limits.motors.power_W; })));
  t.push_back(OmittedAtDefault(PerJoint(
      "motor.rotor_inertia", "kg m^2", {0.0, 100.0},
      "rotor inertia reflected through the gear (N^2 I_rotor): each motor torque gains I_r "
      "qddot; one number or [hip, knee, ankle]",
      [](auto& s) -> auto& { return s.rotor_inertia_kgm2; })));
  t.push_back(Number("limits.velocity", "rad/s", {0.0, 1e6, true},
                     "joint velocity limit qdot_max",
                     [](auto& s) -> auto& { return s.limits.velocity_radps; }));
  t.push_back(Choice<VelocityOn>(
      "limits.velocity_on",
      {{"spline", VelocityOn::kSpline}, {"control_points", VelocityOn::kControlPoints}},
      "what the velocity residuals bound: qdot where it peaks on the continuous spline (what "
      "feasibility judges), or the derivative spline's control points (the paper's form)",
      [](auto& s) -> auto& { return s.velocity_on; }));
  t.push_back(Integer("limits.jumps", {-1, 100},
                      "feasible: exactly this many jumps (flights >= 20 ms entered moving up); "
                      "-1: any number",
                      [](auto& s) -> auto& { return s.limits.jumps; }));
  t.push_back(Number("limits.body_clearance_m", "m", {-10.0, 10.0},
                     "feasible: ankle, knee, hip and trunk top at or above this height",
                     [](auto& s) -> auto& { return s.limits.body_clearance_m; }));
  t.push_back(Number("limits.touchdown_speed", "m/s", {0.0, 10.0, true},
                     "feasible: a heel or toe approaching the ground (touching down, or without "
                     "contact within limits.touchdown_zone_m of it) moves down at most this fast "
                     "(no impact), at every step of the ladder",
                     [](auto& s) -> auto& { return s.limits.touchdown_speed_mps; }));
  t.push_back(Number("limits.touchdown_zone_m", "m", {0.0, 1.0},
                     "a heel or toe without contact this close to the ground is approaching it",
                     [](auto& s) -> auto& { return s.limits.touchdown_zone_m; }));
  t.push_back(Number("limits.step_drift", "", {0.0, 1.0, true},
                     "feasible: J_perf spreads (max - min) by at most this fraction of its value "
                     "at h over the step ladder",
                     [](auto& s) -> auto& { return s.limits.step_drift; }));
  t.push_back(Integer("spline.free", {1, 30}, "free control points per joint",
                      [](auto& s) -> auto& { return s.sim.layout.num_free; }));
  t.push_back(Integer("spline.clamp_start", {3, 10},
                      "control points pinned to q_start (3: rest at t = 0)",
                      [](auto& s) -> auto& { return s.sim.layout.clamp_start; }));
  t.push_back(Integer("spline.clamp_end", {3, 10}, "control points pinned to q_final",
                      [](auto& s) -> auto& { return s.sim.layout.clamp_end; }));
  RunKeyDef free_points;
  free_points.name = "spline.free_points", free_points.type = KeyType::kFreePoints;
  free_points.unit = "rad";
  free_points.doc = "a given motion (3 x spline.free, joint-major): simulate replays it, optimize "
                    "adds it as a start";
  free_points.get = [](const RunSpec& s) {
    return s.free_points ? json(*s.free_points) : json(nullptr);
  };
  free_points.set = [](const json& v, RunSpec* s) {
    if (v.is_null()) {
      s->free_points.reset();
    } else {
      s->free_points = v.get<std::vector<double>>();
    }
  };
  t.push_back(free_points);
  t.push_back(Integer("starts", {0, 256},
                      "LM starts from the initial guesses (linear, hold-extend, sequenced) and "
                      "their perturbations",
                      [](auto& s) -> auto& { return s.starts; }));
  t.push_back(Integer("seed", {0, 2147483647}, "seed of every random choice of the run",
                      [](auto& s) -> auto& { return s.seed; }));
  t.push_back(Number("weights.performance", "1/m", weight, "on (J_target - J_perf)",
                     [](auto& s) -> auto& { return s.weights.performance; }));
  t.push_back(Number("weights.torque", "1/(N m)", weight, "on each torque-limit excess",
                     [](auto& s) -> auto& { return s.weights.torque; }));
  t.push_back(Number("weights.velocity", "s/rad", weight, "on each velocity-limit excess",
                     [](auto& s) -> auto& { return s.weights.velocity; }));
  t.push_back(Number("weights.posture", "1/rad", weight, "on alpha_trunk(t_f)",
                     [](auto& s) -> auto& { return s.weights.posture; }));
  t.push_back(Number("weights.rate", "s/rad", weight, "on alphadot_trunk(t_f)",
                     [](auto& s) -> auto& { return s.weights.rate; }));
  t.push_back(Number("weights.drift", "1/m", weight, "vertical: on x_com(t_f) - x_com(0)",
                     [](auto& s) -> auto& { return s.weights.drift; }));
  t.push_back(Number("weights.height", "1/m", weight,
                     "broad: on max(0, 0.85 z_stand - z_com(t_f))",
                     [](auto& s) -> auto& { return s.weights.height; }));
  t.push_back(Number("weights.touchdown", "s/m", weight,
                     "on each approaching point's downward speed over limits.touchdown_speed",
                     [](auto& s) -> auto& { return s.weights.touchdown; }));
  t.push_back(Integer("solver.max_iterations", {0, 100000}, "LM iterations per stage",
                      [](auto& s) -> auto& { return s.solver.max_iterations; }));
  t.push_back(Number("solver.function_tolerance", "", tolerance, "Ceres function tolerance",
                     [](auto& s) -> auto& { return s.solver.function_tolerance; }));
  t.push_back(Number("solver.gradient_tolerance", "", tolerance, "Ceres gradient tolerance",
                     [](auto& s) -> auto& { return s.solver.gradient_tolerance; }));
  t.push_back(Number("solver.parameter_tolerance", "", tolerance, "Ceres parameter tolerance",
                     [](auto& s) -> auto& { return s.solver.parameter_tolerance; }));
  t.push_back(Integer("solver.continuation_stages", {1, 5},
                      "penalty continuation stages of each LM start (1: none)",
                      [](auto& s) -> auto& { return s.solver.continuation_stages; }));
  t.push_back(Integer("search.evaluations", {0, 100000000},
                      "simulations of the global stage's restarts on the search's ladder, after "
                      "the scouts (0: none, and no scouts)",
                      [](auto& s) -> auto& { return s.search.evaluations; }));
  t.push_back(Number("search.sigma0", "rad", {0.0, 10.0, true}, "initial CMA-ES step size",
                     [](auto& s) -> auto& { return s.search.sigma0; }));
  t.push_back(Integer("search.popsize", {0, 100000},
                      "first restart's population (0: CMA-ES's 4 + floor(3 ln n); task broad: search.scout)",
                      [](auto& s) -> auto& { return s.search.popsize; }));
  t.push_back(OmittedAtDefault(Integer(
      "search.population_growth", {1, 2},
      "each restart's population is the first's times this to the restart's index (2: IPOP-CMA-ES; "
      "1: all restarts alike; task broad: search.scout)",
      [](auto& s) -> auto& { return s.search.population_growth; })));
  t.push_back(OmittedAtDefault(Integer(
      "search.restart_budget", {0, 100000000},
      "a restart ends after at most this many evaluations, and the next one starts (0: only its "
      "stop criteria and search.evaluations; task broad: search.scout)",
      [](auto& s) -> auto& { return s.search.restart_budget; })));
  t.push_back(Integer("search.polish", {0, 256}, "best distinct global candidates polished by LM",
                      [](auto& s) -> auto& { return s.search.polish; }));
  t.push_back(Integer("search.walk", {0, 100000},
                      "linearizations of the ridge walk (SLP along the rules' boundary) from the best "
                      "feasible global row (0: none)",
                      [](auto& s) -> auto& { return s.search.walk; }));
  t.push_back(Number("search.penalty", "m", {0.0, 1e6},
                     "ranking: m of fitness per unit of graded violation (0: feasible first)",
                     [](auto& s) -> auto& { return s.search.penalty; }));
  t.push_back(Number("search.margin", "", {0.0, 0.5},
                     "the search judges with the torque, velocity, trunk-angle, penetration and "
                     "touchdown-zone limits tightened by this fraction (the final judge uses the "
                     "limits themselves)",
                     [](auto& s) -> auto& { return s.search.margin; }));
  t.push_back(Number("search.touchdown_margin", "", {0.0, 0.99},
                     "the global search judges approach speeds against (1 - this) x "
                     "limits.touchdown_speed, and near misses within limits.touchdown_zone_m / "
                     "(1 - this) of the ground",
                     [](auto& s) -> auto& { return s.search.touchdown_margin; }));
  t.push_back(Number("search.drift_margin", "", {0.0, 0.99},
                     "the search judges the spread of J over its ladder against (1 - this) x "
                     "limits.step_drift",
                     [](auto& s) -> auto& { return s.search.drift_margin; }));
  t.push_back(OmittedAtDefault(Integer(
      "search.verify", {0, 1000},
      "per generation, up to this many candidates that would improve the restart's best "
      "feasible one are judged again by the final judge (h..h/64), and only those that pass it "
      "become bests (0: none)",
      [](auto& s) -> auto& { return s.search.verify; })));
  t.push_back(OmittedAtDefault(Integer(
      "search.countermovement", {0, 1},
      "1: the first restart starts from the countermovement guess (the deepest squat, then "
      "extend), the guesses after it one restart later",
      [](auto& s) -> auto& { return s.search.countermovement; })));
  t.push_back(OmittedAtDefault(Choice<SearchSettings::Bounds>(
      "search.bounds",
      {{"penalty", SearchSettings::Bounds::kPenalty},
       {"transform", SearchSettings::Bounds::kTransform}},
      "how the global search meets the joint limits: clamp a point into them and rank it with its "
      "distance outside (penalty), or map every point into them by a transform that folds back "
      "at the faces (transform)",
      [](auto& s) -> auto& { return s.search.bounds; })));
  t.push_back(OmittedAtDefault(Choice<SearchSettings::Restarts>(
      "search.restarts",
      {{"ipop", SearchSettings::Restarts::kIpop},
       {"bipop", SearchSettings::Restarts::kBipop},
       {"bipop-best", SearchSettings::Restarts::kBipopBest},
       {"refine", SearchSettings::Restarts::kRefine}},
      "the global search's restarts: populations growing by search.population_growth (ipop), or "
      "large ones interleaved with small-population, small-step ones (bipop; bipop-best starts "
      "those at the best feasible point so far), or each after the first from the best feasible "
      "point so far with step search.refine_sigma and population search.popsize (refine)",
      [](auto& s) -> auto& { return s.search.restarts; })));
  t.push_back(OmittedAtDefault(Number(
      "search.stagnation_m", "m", {0.0, 1.0},
      "a restart ends when its best fitness has gained at most this over the last "
      "search.stagnation_generations generations (0: never)",
      [](auto& s) -> auto& { return s.search.stagnation_m; })));
  t.push_back(OmittedAtDefault(Integer(
      "search.stagnation_generations", {1, 100000},
      "the window of search.stagnation_m, generations",
      [](auto& s) -> auto& { return s.search.stagnation_generations; })));
  t.push_back(OmittedAtDefault(Integer(
      "search.tol_fun_generations", {0, 100000},
      "CMA-ES stops a restart whose best fitness gained less than 1e-7 over this many "
      "generations (0: 10 + ceil(30 n / population); task broad: search.scout)",
      [](auto& s) -> auto& { return s.search.tol_fun_generations; })));
  t.push_back(OmittedAtDefault(Integer(
      "search.rescue", {0, 1000000},
      "when the global search's best point fails the final judge: this many evaluations of CMA-ES "
      "from it (population 12, step 0.001 rad) ranked by the final judge, its best a row of origin "
      "rescue (0: none)",
      [](auto& s) -> auto& { return s.search.rescue; })));
  t.push_back(Number(
      "search.scout", "", {0.0, 1000.0},
      "evaluations at h of the scouts, per search.evaluations, before the restarts: search.scouts "
      "CMA-ES descents (population search.popsize, step search.scout_sigma) from squat-first "
      "starts, raced by successive halving; restart 0 then refines the best of them with step "
      "search.refine_sigma (0: none; task broad: 0 unless given, and if neither it nor "
      "search.evaluations nor search.popsize is given, 200000 evaluations in descents of "
      "population 384 (search.population_growth 1), each at most 100000 "
      "(search.restart_budget), with search.tol_fun_generations 50)",
      [](auto& s) -> auto& { return s.search.scout; }));
  t.push_back(OmittedAtDefault(Integer(
      "search.scouts", {1, 100000}, "the scouts raced (search.scout)",
      [](auto& s) -> auto& { return s.search.scouts; })));
  t.push_back(Integer(
      "search.rounds", {1, 1000},
      "independent rounds of the global stage, each the scouts' race and the restarts with "
      "search.evaluations of its own (its own random streams; the broad jump: 1 unless given)",
      [](auto& s) -> auto& { return s.search.rounds; }));
  t.push_back(OmittedAtDefault(Integer(
      "search.scout_rung", {0, 100000000},
      "evaluations of each scout in the race's first rung; rung k's survivors run to "
      "scout_rung 2^k (0: the scouts' budget / (2.5 search.scouts))",
      [](auto& s) -> auto& { return s.search.scout_rung; })));
  t.push_back(OmittedAtDefault(Number(
      "search.scout_sigma", "rad", {0.0, 10.0, true}, "the scouts' initial step",
      [](auto& s) -> auto& { return s.search.scout_sigma; })));
  t.push_back(OmittedAtDefault(Number(
      "search.refine_sigma", "rad", {0.0, 10.0, true},
      "the step of restart 0 from the scouts' best point",
      [](auto& s) -> auto& { return s.search.refine_sigma; })));
  t.push_back(Number("search.ladder_cutoff", "", {0.0, 1e6},
                     "a candidate this far from feasible (graded violation) at the coarser steps "
                     "is not simulated at the finer ones (0: always every step)",
                     [](auto& s) -> auto& { return s.search.ladder_cutoff; }));
  t.push_back(Choice<SearchSettings::Ladder>(
      "search.ladder",
      {{"h", SearchSettings::Ladder::kH},
       {"h+h/8", SearchSettings::Ladder::kHAndFinest},
       {"full", SearchSettings::Ladder::kFull}},
      "the steps at which the search judges a candidate: h, h and h/8, or h, h/2, h/4, h/8 (the "
      "final judge is always h, h/2, ..., h/64)",
      [](auto& s) -> auto& { return s.search.ladder; }));

  RunKeyDef design;
  design.name = "design", design.type = KeyType::kDesign;
  design.doc = "co-design: {key: [lo, hi]} optimized with the motion; keys spring.stiffness, "
               "spring.activation_angle_deg, spring.r_knee, spring.r_ankle, masses (4 links, total "
               "fixed), leg.trunk, leg.thigh, leg.calf, leg.heel, leg.toe, leg.thigh_fraction (at "
               "fixed thigh + calf), leg.foot_length (at fixed heel : toe)";
  design.omit_when_default = true;
  design.get = [](const RunSpec& s) {
    json j = json::object();
    for (const DesignBound& d : s.design) j[d.key] = json::array({d.lo, d.hi});
    return j;
  };
  design.set = [](const json& v, RunSpec* s) {
    s->design.clear();
    for (auto it = v.begin(); it != v.end(); ++it) {  // sorted by key: one order per design
      s->design.push_back({it.key(), (*it)[0].get<double>(), (*it)[1].get<double>()});
    }
  };
  t.push_back(design);

  RunKeyDef robust;
  robust.name = "robust", robust.type = KeyType::kScenarios;
  robust.doc = "robust objective: scenario names (or [\"all\"]); the value is the worst case over "
               "them and the nominal model, feasible only if feasible in each; see `validate`";
  robust.omit_when_default = true;
  robust.get = [](const RunSpec& s) { return json(s.robust); };
  robust.set = [](const json& v, RunSpec* s) {
    s->robust.clear();
    for (const auto& n : v) {
      const std::string name = n.get<std::string>();
      if (name != "all") {
        s->robust.push_back(name);
        continue;
      }
      for (const auto& all : RobustScenarioNames()) {  // the robot's own scenarios
        if (s->robot != Variant::kConventional || !IsSpringScenario(all)) s->robust.push_back(all);
      }
    }
    std::sort(s->robust.begin(), s->robust.end());  // one order, one run key
    s->robust.erase(std::unique(s->robust.begin(), s->robust.end()), s->robust.end());
  };
  t.push_back(robust);

  // Defaults: the struct's own, read back through the getters.
  const RunSpec defaults;
  for (RunKeyDef& d : t) d.default_value = d.default_doc.empty() ? d.get(defaults) : json(nullptr);
  for (RunKeyDef& k : t) k.role = RoleOf(k.name);
  return t;
}

// Unknown keys longer than this are cut in messages and get no suggestion.
constexpr size_t kMaxKeyEcho = 64;

std::string Describe(const json& v) {
  std::string s = v.dump();
  return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}

std::string RangeText(const RunKeyDef& k) {
  std::ostringstream os;
  os << (k.min_exclusive ? "> " : ">= ") << k.min;
  if (std::isfinite(k.max)) os << " and <= " << k.max;
  return os.str();
}

// Checks a number against the key's range; appends an issue if not.
void CheckNumber(const RunKeyDef& k, const json& v, const std::string& key,
                 std::vector<SpecIssue>* issues) {
  if (!v.is_number() || v.is_boolean()) {
    issues->push_back({key, "must be a number, got " + Describe(v)});
    return;
  }
  const double x = v.get<double>();
  if (!std::isfinite(x)) {
    issues->push_back({key, "must be finite, got " + Describe(v)});
  } else if (x < k.min || (k.min_exclusive && x == k.min) || x > k.max) {
    std::ostringstream os;
    os << "out of range: " << x << " (must be " << RangeText(k) << ")";
    issues->push_back({key, os.str()});
  }
}

// One number, or [hip, knee, ankle], each in the key's range.
void CheckPerJoint(const RunKeyDef& k, const json& v, const std::string& key,
                   std::vector<SpecIssue>* issues) {
  if (!v.is_array()) {
    CheckNumber(k, v, key, issues);
    return;
  }
  if (v.size() != 3) {
    issues->push_back({key, "must be a number or an array of 3 numbers (hip, knee, ankle), got " +
                                Describe(v)});
    return;
  }
  for (int j = 0; j < 3; ++j) CheckNumber(k, v[j], key + "." + kJointNames[j], issues);
}

void CheckJoints(const json& v, const std::string& key, std::vector<SpecIssue>* issues) {
  if (!v.is_array() || v.size() != 3) {
    issues->push_back({key, "must be an array of 3 numbers (hip, knee, ankle; rad), got " +
                                Describe(v)});
    return;
  }
  for (int j = 0; j < 3; ++j) {
    if (!v[j].is_number() || v[j].is_boolean()) {
      issues->push_back({key, std::string(kJointNames[j]) + " must be a number"});
    } else {
      const double x = v[j].get<double>();
      if (!std::isfinite(x) || x < kJointLower[j] - 1e-12 || x > kJointUpper[j] + 1e-12) {
        std::ostringstream os;
        os << kJointNames[j] << " angle " << x << " rad is outside the joint limits ["
           << kJointLower[j] << ", " << kJointUpper[j] << "]";
        issues->push_back({key, os.str()});
      }
    }
  }
}

void CheckMasses(const json& v, const std::string& key, std::vector<SpecIssue>* issues) {
  if (v.is_string()) {
    try {
      MassSetByName(v.get<std::string>());
    } catch (const std::invalid_argument& e) {
      issues->push_back({key, e.what()});
    }
    return;
  }
  if (!v.is_object()) {
    issues->push_back({key, "must be a set name (paper, I..V) or {trunk, thigh, calf, foot} in kg"});
    return;
  }
  for (const char* link : {"trunk", "thigh", "calf", "foot"}) {
    if (!v.contains(link)) issues->push_back({key + "." + link, "missing link mass"});
  }
  for (auto it = v.begin(); it != v.end(); ++it) {
    const std::string sub = key + "." + it.key();
    if (it.key() != "trunk" && it.key() != "thigh" && it.key() != "calf" && it.key() != "foot") {
      issues->push_back({sub, "unknown link (expected trunk, thigh, calf, foot)"});
    } else if (!it->is_number() || it->is_boolean() || !std::isfinite(it->get<double>()) ||
               it->get<double>() <= 0.0 || it->get<double>() > 1000.0) {
      issues->push_back({sub, "link mass must be a number > 0 and <= 1000 kg, got " +
                                  Describe(*it)});
    }
  }
}

void CheckFreePoints(const json& v, const std::string& key, std::vector<SpecIssue>* issues) {
  if (!v.is_array()) {
    issues->push_back({key, "must be an array of 3 x spline.free numbers (rad)"});
    return;
  }
  for (const auto& x : v) {
    if (!x.is_number() || x.is_boolean() || !std::isfinite(x.get<double>())) {
      issues->push_back({key, "must hold finite numbers only, got " + Describe(x)});
      return;
    }
  }
}

// {key: [lo, hi]}: design keys only, lo < hi, both inside the key's own range.
void CheckDesign(const json& v, const std::string& key, std::vector<SpecIssue>* issues) {
  if (!v.is_object()) {
    issues->push_back({key, "must be an object {design key: [lo, hi]}"});
    return;
  }
  for (auto it = v.begin(); it != v.end(); ++it) {
    const std::string sub = key + "." + it.key();
    const auto& names = DesignKeyNames();
    if (std::find(names.begin(), names.end(), it.key()) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      issues->push_back({sub, "not a design key (design keys: " + list + ")"});
      continue;
    }
    const json& b = *it;
    if (!b.is_array() || b.size() != 2 || !b[0].is_number() || !b[1].is_number() ||
        b[0].is_boolean() || b[1].is_boolean() || !std::isfinite(b[0].get<double>()) ||
        !std::isfinite(b[1].get<double>())) {
      issues->push_back({sub, "must be [lo, hi], two finite numbers, got " + Describe(b)});
      continue;
    }
    const double lo = b[0].get<double>(), hi = b[1].get<double>();
    if (!(lo < hi)) {
      issues->push_back({sub, "needs lo < hi, got " + Describe(b)});
      continue;
    }
    // Ranges of the coordinates that are not run keys: a link mass in (0,
    // 1000] kg; leg.thigh_fraction in (0, 0.99]; leg.foot_length in (0, 2] m.
    RunKeyDef range;
    range.min = 0.0, range.min_exclusive = true;
    range.max = it.key() == "masses" ? 1000.0 : it.key() == "leg.thigh_fraction" ? 0.99 : 2.0;
    const bool derived = it.key() == "masses" || it.key() == "leg.thigh_fraction" || it.key() == "leg.foot_length";
    const RunKeyDef* k = derived ? &range : FindRunKey(it.key());
    for (const double x : {lo, hi}) {
      if (x < k->min || (k->min_exclusive && x == k->min) || x > k->max) {
        std::ostringstream os;
        os << "bound " << x << " is outside the key's range (must be " << RangeText(*k) << ")";
        issues->push_back({sub, os.str()});
      }
    }
  }
}

// A list of distinct scenario names of RobustScenarioNames(), or "all".
void CheckScenarios(const json& v, const std::string& key, std::vector<SpecIssue>* issues) {
  std::string list = "all";
  for (const auto& n : RobustScenarioNames()) list += ", " + n;
  if (!v.is_array()) {
    issues->push_back({key, "must be a list of scenario names (" + list + ")"});
    return;
  }
  const auto& names = RobustScenarioNames();
  for (const auto& n : v) {
    if (!n.is_string() || (n.get<std::string>() != "all" &&
                           std::find(names.begin(), names.end(), n.get<std::string>()) == names.end())) {
      issues->push_back({key, "not a scenario: " + Describe(n) + " (scenarios: " + list + ")"});
    }
  }
}

void CheckValue(const RunKeyDef& k, const json& v, const std::string& key,
                std::vector<SpecIssue>* issues) {
  if (v.is_null() && k.default_value.is_null()) return;  // "use the default"
  switch (k.type) {
    case KeyType::kNumber:
      CheckNumber(k, v, key, issues);
      break;
    case KeyType::kInteger:
      if (!v.is_number_integer() &&
          !(v.is_number_float() && std::floor(v.get<double>()) == v.get<double>())) {
        issues->push_back({key, "must be an integer, got " + Describe(v)});
      } else {
        CheckNumber(k, v, key, issues);
      }
      break;
    case KeyType::kChoice: {
      std::string list;
      for (const auto& c : k.choices) list += (list.empty() ? "" : ", ") + c;
      if (!v.is_string() ||
          std::find(k.choices.begin(), k.choices.end(), v.get<std::string>()) == k.choices.end()) {
        issues->push_back({key, "must be one of " + list + ", got " + Describe(v)});
      }
      break;
    }
    case KeyType::kJoints:
      CheckJoints(v, key, issues);
      break;
    case KeyType::kPerJoint:
      CheckPerJoint(k, v, key, issues);
      break;
    case KeyType::kMasses:
      CheckMasses(v, key, issues);
      break;
    case KeyType::kFreePoints:
      CheckFreePoints(v, key, issues);
      break;
    case KeyType::kDesign:
      CheckDesign(v, key, issues);
      break;
    case KeyType::kScenarios:
      CheckScenarios(v, key, issues);
      break;
  }
}

const char* TypeName(KeyType t) {
  switch (t) {
    case KeyType::kNumber: return "number";
    case KeyType::kInteger: return "integer";
    case KeyType::kChoice: return "choice";
    case KeyType::kJoints: return "joints";
    case KeyType::kPerJoint: return "per joint";
    case KeyType::kFreePoints: return "control points";
    case KeyType::kMasses: return "masses";
    case KeyType::kDesign: return "design";
    case KeyType::kScenarios: return "scenarios";
  }
  return "";
}

// The default as written in docs: the JSON, or how it is chosen.
std::string DefaultText(const RunKeyDef& k) {
  if (!k.default_doc.empty()) return k.default_doc;
  if (k.default_value.is_null()) return "none";
  if (k.default_value.is_string()) return k.default_value.get<std::string>();
  return k.default_value.dump();
}

}  // namespace

SpecError::SpecError(std::vector<SpecIssue> issues)
    : std::invalid_argument([&] {
        std::string msg;
        for (const auto& i : issues) msg += (msg.empty() ? "" : "\n") + i.key + ": " + i.message;
        return msg;
      }()),
      issues_(std::move(issues)) {}

const std::vector<RunKeyDef>& RunKeyDefs() {
  static const std::vector<RunKeyDef> table = MakeTable();
  return table;
}

const char* KeyRoleName(KeyRole role) {
  switch (role) {
    case KeyRole::kMotion: return "motion";
    case KeyRole::kCell: return "cell";
    case KeyRole::kSearch: return "search";
    case KeyRole::kSeed: return "seed";
  }
  return "?";
}

const RunKeyDef* FindRunKey(const std::string& name) {
  for (const auto& k : RunKeyDefs()) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

const std::vector<std::string>& RunKeyNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& k : RunKeyDefs()) n.push_back(k.name);
    return n;
  }();
  return names;
}

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string ClosestRunKey(const std::string& key) {
  std::string best;
  size_t best_d = SIZE_MAX;
  for (const auto& name : RunKeyNames()) {
    const size_t d = EditDistance(key, name);
    if (d < best_d) best_d = d, best = name;
  }
  return best;
}

std::vector<SpecIssue> CheckRunKeys(const json& keys, const std::string& where) {
  std::vector<SpecIssue> issues;
  const std::string pre = where.empty() ? "" : where + ": ";
  if (!keys.is_object()) {
    issues.push_back({where.empty() ? "run keys" : where, "must be a JSON object of run keys"});
    return issues;
  }
  for (auto it = keys.begin(); it != keys.end(); ++it) {
    const RunKeyDef* k = FindRunKey(it.key());
    if (k) {
      CheckValue(*k, *it, pre + it.key(), &issues);
    } else if (it.key().size() > kMaxKeyEcho) {
      // Long names are neither echoed whole nor compared (edit distance is quadratic).
      issues.push_back({pre + it.key().substr(0, kMaxKeyEcho) + "...",
                        "unknown key (" + std::to_string(it.key().size()) + " characters)"});
    } else {
      issues.push_back(
          {pre + it.key(), "unknown key (did you mean '" + ClosestRunKey(it.key()) + "'?)"});
    }
  }
  return issues;
}

std::string RunKeysMarkdown() {
  std::ostringstream os;
  os << "| key | role | type | default | unit | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& k : RunKeyDefs()) {
    std::string type = TypeName(k.type);
    if (k.type == KeyType::kChoice) {
      type.clear();
      for (const auto& c : k.choices) type += (type.empty() ? "" : ", ") + ("`" + c + "`");
    } else if (k.type == KeyType::kNumber || k.type == KeyType::kInteger ||
               k.type == KeyType::kPerJoint) {
      type += " " + RangeText(k);
    }
    os << "| `" << k.name << "` | " << KeyRoleName(k.role) << " | " << type << " | " << DefaultText(k) << " | " << k.unit << " | "
       << k.doc << " |\n";
  }
  return os.str();
}

json RunKeysJson() {
  json out = json::array();
  for (const auto& k : RunKeyDefs()) {
    json j = {{"name", k.name},
              {"role", KeyRoleName(k.role)},
              {"type", TypeName(k.type)},
              {"default", k.default_value},
              {"unit", k.unit},
              {"doc", k.doc}};
    if (!k.default_doc.empty()) j["default_doc"] = k.default_doc;
    if (k.type == KeyType::kNumber || k.type == KeyType::kInteger || k.type == KeyType::kPerJoint) {
      j["min"] = k.min, j["min_exclusive"] = k.min_exclusive;
      j["max"] = std::isfinite(k.max) ? json(k.max) : json(nullptr);
    }
    if (!k.choices.empty()) j["choices"] = k.choices;
    out.push_back(j);
  }
  return out;
}

}  // namespace jumpsweep
