#include "engine/report/stick_figure.h"

namespace jumpsweep::report {
namespace {

// `from` + R(alpha) (rx, rz), m.
Point2 Along(const Point2& from, double alpha, double rx, double rz) {
  const double c = std::cos(alpha), s = std::sin(alpha);
  return {from.x + c * rx - s * rz, from.z + s * rx + c * rz};
}

}  // namespace

StickFigure StickFigureAt(const RobotModel& m, const MotionSample& s) {
  const double a_foot = s.alpha_foot_rad;
  const double a_calf = a_foot - s.q_ankle_rad;
  const double a_thigh = a_calf - s.q_knee_rad;
  const double a_trunk = a_thigh - s.q_hip_rad;
  StickFigure f;
  f.ankle = {s.x_m, s.z_m};
  f.heel = Along(f.ankle, a_foot, -m.heel_m, -m.d_m);
  f.toe = Along(f.ankle, a_foot, m.toe_m, -m.d_m);
  f.knee = Along(f.ankle, a_calf, 0, m.c_m);
  f.hip = Along(f.knee, a_thigh, 0, m.b_m);
  f.top = Along(f.hip, a_trunk, 0, m.a_m);
  f.spring_from = m.variant == Variant::kMonoarticular ? Along(f.ankle, a_calf, -m.f_m, m.c_m)
                                                       : Along(f.knee, a_thigh, -m.f_m, 0);
  f.spring_to = Along(f.ankle, a_foot, -m.f_m, 0);
  return f;
}

KeyFrames FindKeyFrames(const std::vector<MotionSample>& samples, double takeoff_time_s) {
  KeyFrames k;
  const int n = static_cast<int>(samples.size());
  k.end = n - 1;
  if (n > 1 && std::isfinite(takeoff_time_s)) {
    const double h = samples[1].t_s - samples[0].t_s;
    const int i = static_cast<int>(std::lround((takeoff_time_s - samples[0].t_s) / h));
    if (i >= 0 && i < n) k.takeoff = i;
  }
  const int split = k.takeoff >= 0 ? k.takeoff : n - 1;
  const auto lower = [&](int a, int b) { return samples[b].com_z_m < samples[a].com_z_m; };
  for (int i = 0; i <= split; ++i) {
    if (lower(k.crouch, i)) k.crouch = i;
  }
  k.apex = k.takeoff >= 0 ? k.takeoff : 0;
  for (int i = k.apex; i < n; ++i) {
    if (lower(i, k.apex)) k.apex = i;
  }
  return k;
}

}  // namespace jumpsweep::report
