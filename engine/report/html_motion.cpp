#include "engine/report/html_motion.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/report/format.h"
#include "engine/spec/design.h"
#include "engine/spec/run_spec.h"
#include "engine/report/html_text.h"

namespace jumpsweep::report {
namespace {

// Drawing units: the SVGs' user unit is 1 mm of the plane, y = -z (SVG's y
// points down), coordinates rounded to whole millimetres.
std::string Mm(double metres) {
  if (!std::isfinite(metres)) return "0";  // a missing value (NULL) is never drawn from
  const long v = std::lround(metres * 1000);
  return std::to_string(v == 0 ? 0 : v);  // no "-0"
}
std::string Pt(const Point2& p) { return Mm(p.x) + "," + Mm(-p.z); }

double Num(const store::Value& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<int64_t>(&v)) return static_cast<double>(*i);
  return NAN;
}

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

Box Extent(const RobotModel& m, const std::vector<MotionSample>& samples, double pad_m) {
  Box b;
  for (const MotionSample& s : samples) {
    const StickFigure f = StickFigureAt(m, s);
    for (const Point2& p : {f.heel, f.toe, f.ankle, f.knee, f.hip, f.top}) b.Add(p);
    b.Add({s.com_x_m, s.com_z_m});
  }
  if (!(b.x1 >= b.x0)) b.x0 = b.x1 = 0;
  b.x0 -= pad_m, b.x1 += pad_m, b.z0 -= pad_m / 2, b.z1 += pad_m;
  return b;
}

// viewBox of `b` (mm) and its size in px at `px_per_m`.
std::string ViewBox(const Box& b, double px_per_m) {
  const long x = std::lround(b.x0 * 1000), y = std::lround(-b.z1 * 1000);
  const long w = std::lround((b.x1 - b.x0) * 1000), h = std::lround((b.z1 - b.z0) * 1000);
  return "viewBox=\"" + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(w) +
         " " + std::to_string(h) + "\" width=\"" + std::to_string(std::lround(w * px_per_m / 1000)) +
         "\" height=\"" + std::to_string(std::lround(h * px_per_m / 1000)) + "\"";
}

std::string FootPoints(const StickFigure& f) { return Pt(f.heel) + " " + Pt(f.toe) + " " + Pt(f.ankle); }
std::string LegPoints(const StickFigure& f) {
  return Pt(f.ankle) + " " + Pt(f.knee) + " " + Pt(f.hip) + " " + Pt(f.top);
}
std::string SpringPath(const StickFigure& f) { return "M" + Pt(f.spring_from) + "L" + Pt(f.spring_to); }

// A normal force as an upward arrow from the contact point `p`: `mm_per_N`
// mm per N; the same path commands at any force (zero: a point), so SMIL
// interpolates between frames.
std::string ArrowPath(const Point2& p, double force_N, double mm_per_N) {
  const double len = std::isfinite(force_N) && force_N > 0 ? force_N * mm_per_N : 0;
  const long l = std::lround(len), h = std::lround(std::min(15.0, len / 3));
  return "M" + Pt(p) + "v" + std::to_string(-l) + "m" + std::to_string(-h) + "," + std::to_string(h) +
         "l" + std::to_string(h) + "," + std::to_string(-h) + "l" + std::to_string(h) + "," +
         std::to_string(h);
}

// Arrow scale: the motion's peak normal force is 250 mm long.
double ArrowScale(const std::vector<MotionSample>& samples, double* peak_N) {
  double peak = 0;
  for (const MotionSample& s : samples) {
    for (double f : {s.f_heel_n_N, s.f_toe_n_N}) {
      if (std::isfinite(f)) peak = std::max(peak, f);
    }
  }
  *peak_N = peak;
  return peak > 0 ? 250 / peak : 0;
}

// The figure's styles are classes of the page's style sheet (html_text.cpp:
// .m-ground, .m-com, .m-foot, .m-leg, .m-joint, .m-spring, .m-force,
// .m-dot), written once per page rather than on every element.
const char* const kGround = "class=\"m-ground\"";
const char* const kComPath = "class=\"m-com\"";
const char* const kFoot = "class=\"m-foot\"";
const char* const kLeg = "class=\"m-leg\"";
const char* const kSpring = "class=\"m-spring\"";
const char* const kArrow = "class=\"m-force\"";

std::string ComPolyline(const std::vector<MotionSample>& samples, const std::vector<int>& frames) {
  std::string pts;
  for (int i : frames) {
    if (std::isfinite(samples[i].com_x_m)) pts += Pt({samples[i].com_x_m, samples[i].com_z_m}) + " ";
  }
  if (!pts.empty()) pts.pop_back();
  return "<polyline points=\"" + pts + "\" " + kComPath + "/>\n";
}

std::string GroundLine(const Box& b) {
  return "<line x1=\"" + Mm(b.x0) + "\" x2=\"" + Mm(b.x1) + "\" y1=\"0\" y2=\"0\" " + kGround + "/>\n";
}

// The frames the animation shows: every `stride`-th step and the last.
std::vector<int> Frames(int n, int max_frames) {
  const int stride = std::max(1, (n - 1 + max_frames - 2) / (max_frames - 1));
  std::vector<int> f;
  for (int i = 0; i < n; i += stride) f.push_back(i);
  if (f.back() != n - 1) f.push_back(n - 1);
  return f;
}

// "a;b;c" of `text(i)` over the frames.
template <typename F>
std::string Values(const std::vector<int>& frames, F&& text) {
  std::string v;
  for (int i : frames) v += text(i) + ";";
  v.pop_back();
  return v;
}

// The latest step at or before `i` with a COM (a NULL COM holds the dot).
int LastCom(const std::vector<MotionSample>& samples, int i) {
  while (i > 0 && !(std::isfinite(samples[i].com_x_m) && std::isfinite(samples[i].com_z_m))) --i;
  return i;
}

}  // namespace

std::vector<MotionSample> LoadMotionSamples(store::Store& store, const std::string& key) {
  const store::Table t = store.SampleColumns(key, {"t_s", "x_m", "z_m", "alpha_foot_rad", "q_hip_rad", "q_knee_rad",
                                                "q_ankle_rad", "com_x_m", "com_z_m", "f_heel_n_N", "f_toe_n_N",
                                                "spring_tension_N", "spring_engaged"});
  std::vector<MotionSample> out;
  for (const auto& r : t.rows) {
    MotionSample s;
    s.t_s = Num(r[0]), s.x_m = Num(r[1]), s.z_m = Num(r[2]), s.alpha_foot_rad = Num(r[3]);
    s.q_hip_rad = Num(r[4]), s.q_knee_rad = Num(r[5]), s.q_ankle_rad = Num(r[6]);
    s.com_x_m = Num(r[7]), s.com_z_m = Num(r[8]);
    s.f_heel_n_N = Num(r[9]), s.f_toe_n_N = Num(r[10]), s.spring_tension_N = Num(r[11]);
    s.spring_engaged = Num(r[12]) > 0.5;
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

std::string MotionFilmStrip(const RobotModel& m, const std::vector<MotionSample>& samples,
                            const KeyFrames& keys) {
  if (samples.empty()) return "";
  const Box box = Extent(m, samples, 0.06);
  const std::vector<int> path_frames = Frames(static_cast<int>(samples.size()), 100);
  const std::string com_path = ComPolyline(samples, path_frames), ground = GroundLine(box);
  double peak_N = 0;
  const double mm_per_N = ArrowScale(samples, &peak_N);
  std::vector<std::pair<const char*, int>> panels = {{"start", keys.start}, {"deepest crouch", keys.crouch}};
  if (keys.takeoff >= 0) panels.push_back({"take-off", keys.takeoff});
  panels.push_back({"apex", keys.apex});
  panels.push_back({"end", keys.end});
  std::ostringstream out;
  out << "<div class=\"film\">\n";
  for (const auto& [name, i] : panels) {
    const MotionSample& s = samples[i];
    const StickFigure f = StickFigureAt(m, s);
    const std::string label = std::string(name) + ", t = " + Fixed(s.t_s, 3) + " s";
    out << "<figure class=\"frame\"><svg " << ViewBox(box, 150) << " role=\"img\" aria-label=\""
        << HtmlEscape("The leg at " + label) << "\">\n"
        << ground << com_path;
    if (m.HasSpring() && s.spring_engaged) out << "<path d=\"" << SpringPath(f) << "\" " << kSpring << "/>\n";
    out << "<polygon points=\"" << FootPoints(f) << "\" " << kFoot << "/>\n<polyline points=\""
        << LegPoints(f) << "\" " << kLeg << "/>\n";
    for (const Point2& j : {f.ankle, f.knee, f.hip}) {
      out << "<circle cx=\"" << Mm(j.x) << "\" cy=\"" << Mm(-j.z) << "\" r=\"12\" class=\"m-joint\"/>\n";
    }
    out << "<path d=\"" << ArrowPath(f.heel, s.f_heel_n_N, mm_per_N) << "\" " << kArrow
        << "/>\n<path d=\"" << ArrowPath(f.toe, s.f_toe_n_N, mm_per_N) << "\" " << kArrow << "/>\n";
    if (std::isfinite(s.com_x_m)) {
      out << "<circle cx=\"" << Mm(s.com_x_m) << "\" cy=\"" << Mm(-s.com_z_m)
          << "\" r=\"14\" class=\"m-dot\"/>\n";
    }
    out << "</svg><figcaption>" << HtmlEscape(label) << "</figcaption></figure>\n";
  }
  out << "</div>\n<p class=\"legend\">One scale in every frame (150 px per m): the leg (blue), the "
         "COM (orange dot) and its path over the motion (dashed), the spring while engaged "
         "(green), the heel and toe normal forces (red arrows, "
      << Fixed(peak_N, 0) << " N, the motion's peak, is 25 cm); the ground is z = 0.</p>\n";
  return out.str();
}

std::string MotionAnimation(const RobotModel& m, const std::vector<MotionSample>& samples) {
  if (samples.size() < 2) return "";
  const int n = static_cast<int>(samples.size());
  const std::vector<int> frames = Frames(n, 100);
  const Box box = Extent(m, samples, 0.08);
  std::vector<StickFigure> fig(n);
  for (int i : frames) fig[i] = StickFigureAt(m, samples[i]);
  const double t0 = samples.front().t_s, span = samples.back().t_s - t0;
  const std::string dur = Short(span * kSlowMotion) + "s";
  // Frames are evenly spaced in time unless the last is closer; then each
  // animation carries its key times (fractions of the duration).
  const bool even = (n - 1) % std::max(1, frames.size() > 1 ? frames[1] : 1) == 0;
  const std::string key_times =
      even ? "" : " keyTimes=\"" + Values(frames, [&](int i) { return Short((samples[i].t_s - t0) / span); }) + "\"";
  const auto animate = [&](const char* attr, const std::string& values) {
    return std::string("<animate attributeName=\"") + attr + "\" dur=\"" + dur +
           "\" repeatCount=\"indefinite\" values=\"" + values + "\"" + key_times + "/>";
  };
  double peak_N = 0;
  const double mm_per_N = ArrowScale(samples, &peak_N);

  std::ostringstream out;
  out << "<svg class=\"motion\" " << ViewBox(box, 320) << " role=\"img\" aria-label=\""
      << "The motion, " << Fixed(span, 3) << " s played in a loop at 1/" << Short(kSlowMotion)
      << " speed\">\n<title>The motion at 1/" << Short(kSlowMotion) << " speed</title>\n"
      << GroundLine(box) << ComPolyline(samples, frames);
  if (m.HasSpring()) {
    // Shown while engaged: a discrete opacity, one key per change.
    std::string values, times;
    bool last = false;
    for (int k = 0; k < n; ++k) {
      if (k == 0 || samples[k].spring_engaged != last) {
        last = samples[k].spring_engaged;
        values += std::string(last ? "1" : "0") + ";";
        times += Short((samples[k].t_s - t0) / span) + ";";
      }
    }
    values.pop_back(), times.pop_back();
    out << "<path d=\"" << SpringPath(fig[0]) << "\" " << kSpring << " opacity=\""
        << (samples[0].spring_engaged ? 1 : 0) << "\">"
        << animate("d", Values(frames, [&](int i) { return SpringPath(fig[i]); }))
        << "<animate attributeName=\"opacity\" dur=\"" << dur
        << "\" repeatCount=\"indefinite\" calcMode=\"discrete\" values=\"" << values
        << "\" keyTimes=\"" << times << "\"/></path>\n";
  }
  out << "<polygon points=\"" << FootPoints(fig[0]) << "\" " << kFoot << ">"
      << animate("points", Values(frames, [&](int i) { return FootPoints(fig[i]); }))
      << "</polygon>\n<polyline points=\"" << LegPoints(fig[0]) << "\" " << kLeg << ">"
      << animate("points", Values(frames, [&](int i) { return LegPoints(fig[i]); }))
      << "</polyline>\n";
  out << "<path d=\"" << ArrowPath(fig[0].heel, samples[0].f_heel_n_N, mm_per_N) << "\" " << kArrow
      << ">" << animate("d", Values(frames, [&](int i) {
           return ArrowPath(fig[i].heel, samples[i].f_heel_n_N, mm_per_N);
         }))
      << "</path>\n<path d=\"" << ArrowPath(fig[0].toe, samples[0].f_toe_n_N, mm_per_N) << "\" "
      << kArrow << ">" << animate("d", Values(frames, [&](int i) {
           return ArrowPath(fig[i].toe, samples[i].f_toe_n_N, mm_per_N);
         }))
      << "</path>\n";
  if (std::isfinite(samples[0].com_x_m)) {
    out << "<circle cx=\"" << Mm(samples[0].com_x_m) << "\" cy=\"" << Mm(-samples[0].com_z_m)
        << "\" r=\"16\" class=\"m-dot\">"
        << animate("cx", Values(frames, [&](int i) { return Mm(samples[LastCom(samples, i)].com_x_m); }))
        << animate("cy", Values(frames, [&](int i) { return Mm(-samples[LastCom(samples, i)].com_z_m); }))
        << "</circle>\n";
  }
  // The time bar along the bottom: its filled part is t / t_f.
  const std::string bar_y = std::to_string(std::lround(-box.z0 * 1000) - 20);
  out << "<rect x=\"" << Mm(box.x0) << "\" y=\"" << bar_y << "\" width=\"" << Mm(box.x1 - box.x0)
      << "\" height=\"12\" fill=\"#ddd\"/>\n<rect x=\"" << Mm(box.x0) << "\" y=\"" << bar_y
      << "\" width=\"0\" height=\"12\" fill=\"#444\"><animate attributeName=\"width\" dur=\"" << dur
      << "\" repeatCount=\"indefinite\" values=\"0;" << Mm(box.x1 - box.x0) << "\"/></rect>\n</svg>\n";
  out << "<p class=\"legend\">The whole motion (" << Fixed(span, 3) << " s, " << frames.size()
      << " frames) in a loop at 1/" << Short(kSlowMotion)
      << " speed: the leg, the spring while engaged (green), the heel and toe normal forces (red, "
      << Fixed(peak_N, 0) << " N is 25 cm), the COM (orange) and its path; the grey bar is the "
         "time.</p>\n";
  return out.str();
}

}  // namespace jumpsweep::report
