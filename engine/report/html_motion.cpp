#include "engine/report/html_motion.h"

#include <algorithm>
#include <cmath>

#include "engine/report/stored_value.h"
#include "engine/spec/design.h"
#include "engine/spec/run_spec.h"

namespace jumpsweep::report {
namespace {

// The extent of every figure point and the COM over the motion, with the
// ground at z = 0 in view, m.
struct Box {
  double x0 = INFINITY, x1 = -INFINITY, z0 = 0, z1 = 0;
  void Add(const Point2& p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.z)) return;
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    z0 = std::min(z0, p.z), z1 = std::max(z1, p.z);
  }
};

Box Extent(const RobotModel& m, const std::vector<MotionSample>& samples) {
  Box b;
  for (const MotionSample& s : samples) {
    const StickFigure f = StickFigureAt(m, s);
    for (const Point2& p : {f.heel, f.toe, f.ankle, f.knee, f.hip, f.top}) b.Add(p);
    b.Add({s.com_x_m, s.com_z_m});
  }
  if (!(b.x1 >= b.x0)) b.x0 = b.x1 = 0;
  return b;
}

}  // namespace

std::vector<MotionSample> LoadMotionSamples(const store::ReportReads& reads,
                                            const std::string& key) {
  const store::Table t = reads.SampleColumns(
      key, {"t_s", "x_m", "z_m", "alpha_foot_rad", "q_hip_rad", "q_knee_rad", "q_ankle_rad",
            "com_x_m", "com_z_m", "f_heel_n_N", "f_toe_n_N", "spring_tension_N", "spring_engaged"});
  std::vector<MotionSample> out;
  for (const auto& r : t.rows) {
    MotionSample s;
    s.t_s = Number(r[0]), s.x_m = Number(r[1]), s.z_m = Number(r[2]), s.alpha_foot_rad = Number(r[3]);
    s.q_hip_rad = Number(r[4]), s.q_knee_rad = Number(r[5]), s.q_ankle_rad = Number(r[6]);
    s.com_x_m = Number(r[7]), s.com_z_m = Number(r[8]);
    s.f_heel_n_N = Number(r[9]), s.f_toe_n_N = Number(r[10]), s.spring_tension_N = Number(r[11]);
    s.spring_engaged = Number(r[12]) > 0.5;
    // A row without a pose cannot be drawn; the figure stops before it.
    if (!std::isfinite(s.t_s) || !std::isfinite(s.x_m) || !std::isfinite(s.z_m) ||
        !std::isfinite(s.alpha_foot_rad) || !std::isfinite(s.q_hip_rad) ||
        !std::isfinite(s.q_knee_rad) || !std::isfinite(s.q_ankle_rad)) {
      break;
    }
    out.push_back(s);
  }
  return out;
}

RobotModel FigureModel(const nlohmann::json& spec, const std::string& design_json) {
  try {
    RunSpec s = ResolveRunSpec(spec);
    if (!s.design.empty()) {  // the winning design's leg and masses (else the nominal design's)
      if (const auto d = SpecAtStoredDesign(s, nlohmann::json::parse(design_json, nullptr, false))) s = *d;
    }
    return s.Model();  // the run's own leg
  } catch (const std::exception&) {
    RobotModel m;  // a spec this binary cannot resolve: Table I's lengths
    const std::string robot = spec.is_object() ? spec.value("robot", "") : "";
    m.variant = robot == "biarticular"     ? Variant::kBiarticular
                : robot == "monoarticular" ? Variant::kMonoarticular
                                           : Variant::kConventional;
    return m;
  }
}

nlohmann::json MotionData(const RobotModel& m, const std::vector<MotionSample>& samples,
                          const KeyFrames& keys) {
  if (samples.size() < 2) return nullptr;
  const Box b = Extent(m, samples);
  const auto mm = [](double metres) { return std::lround(metres * 1000); };
  nlohmann::json spring = nullptr;
  if (m.HasSpring()) spring = m.variant == Variant::kMonoarticular ? "calf" : "thigh";
  return {{"leg_m", {{"a", m.a_m}, {"b", m.b_m}, {"c", m.c_m}, {"d", m.d_m},
                     {"heel", m.heel_m}, {"toe", m.toe_m}, {"f", m.f_m}}},
          {"spring", spring},
          {"n", samples.size()},
          {"slow_motion", kSlowMotion},
          {"extent_mm", {mm(b.x0), mm(b.x1), mm(b.z0), mm(b.z1)}},
          {"keys", {{"start", keys.start}, {"crouch", keys.crouch}, {"takeoff", keys.takeoff},
                    {"apex", keys.apex}, {"end", keys.end}}}};
}

}  // namespace jumpsweep::report
