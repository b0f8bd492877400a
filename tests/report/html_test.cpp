// The HTML report's pieces: escaping, data: URIs, the SVG plot, a grid's
// cells with their run links, the stick figure and its animation.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "engine/dynamics/kinematics.h"
#include "engine/report/html_motion.h"
#include "engine/report/html_page.h"
#include "engine/report/html_phase_timeline.h"
#include "engine/report/html_text.h"
#include "engine/report/svg_plot.h"

using namespace jumpsweep::report;

TEST_CASE("HtmlEscape escapes markup and quotes") {
  CHECK(HtmlEscape("a<b & \"c\" 'd'>") == "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
  CHECK(HtmlEscape("θ0=-90°") == "θ0=-90°");
}

TEST_CASE("DataUri is base64 (RFC 4648 test vectors)") {
  CHECK(DataUri("text/plain", "") == "data:text/plain;base64,");
  CHECK(DataUri("text/plain", "f") == "data:text/plain;base64,Zg==");
  CHECK(DataUri("text/plain", "fo") == "data:text/plain;base64,Zm8=");
  CHECK(DataUri("text/plain", "foo") == "data:text/plain;base64,Zm9v");
  CHECK(DataUri("text/plain", "foobar") == "data:text/plain;base64,Zm9vYmFy");
}

TEST_CASE("SvgLinePlot has a size, one path per series, gaps at NaN") {
  const std::string svg = SvgLinePlot("Angles <rad>", "t (s)", "rad", {0, 1, 2, 3},
                                      {{"hip", {0, 1, NAN, 2}}, {"knee", {1, 1, 1, 1}}});
  CHECK(svg.find("width=\"480\"") != std::string::npos);
  CHECK(svg.find("Angles &lt;rad&gt;") != std::string::npos);
  size_t paths = 0;
  for (size_t p = svg.find("<path"); p != std::string::npos; p = svg.find("<path", p + 1)) ++paths;
  CHECK(paths == 2);
  // hip: a line 0-1, then a new move after the gap.
  const size_t hip = svg.find("<path d=\"M");
  const std::string d = svg.substr(hip, svg.find('"', hip + 9) - hip);
  CHECK(d.find('M', 10) != std::string::npos);
}

TEST_CASE("GridHtml links cells with a run and marks the rest") {
  Grid g;
  g.title = "T";
  g.corner = "c";
  g.columns = {"a", "b"};
  g.row_labels = {"r"};
  const std::string key = "0123456789ab" + std::string(52, 'c');  // a run key: 64 hex digits
  g.cells = {{{"0.3000", "0.2500", key}, {"missing", "0.1000", ""}}};
  const std::string html = GridHtml(g, "t1");
  CHECK(html.find("href=\"runs/0123456789ab.html\"><span class=\"engine\">0.3000</span>") !=
        std::string::npos);
  CHECK(html.find("<span class=\"engine mark\">missing</span>") != std::string::npos);
  CHECK(html.find("paper <span class=\"paper-value\">0.1000</span>") != std::string::npos);
  CHECK(html.find("id=\"t1\"") != std::string::npos);
}

TEST_CASE("A run key names a page and a link only when it is 64 lowercase hex digits") {
  CHECK(Key12(std::string(64, 'a')) == std::string(12, 'a'));
  for (const std::string& bad : {std::string("0123456789abcdef"), "/tmp/x/PWN" + std::string(54, 'a'),
                                "../../../../" + std::string(52, 'a'), "<svg onload=" + std::string(52, 'a'),
                                std::string(64, 'A'), std::string(63, 'a') + "g", std::string(65, 'a')}) {
    CHECK_THROWS_AS(Key12(bad), jumpsweep::store::DbError);
  }
  Grid g;
  g.columns = {"a"};
  g.row_labels = {"r"};
  g.cells = {{{"1", "2", "<svg onload=" + std::string(52, 'a')}}};
  CHECK_THROWS_AS(GridHtml(g, "t"), jumpsweep::store::DbError);
}

// The stick figure's points against the engine's kinematics
// (engine/dynamics/kinematics.h) and MODEL.md §1-§2.
namespace {

jumpsweep::report::MotionSample Pose(double x, double z, double alpha, double hip, double knee,
                                     double ankle) {
  jumpsweep::report::MotionSample s;
  s.x_m = x, s.z_m = z, s.alpha_foot_rad = alpha;
  s.q_hip_rad = hip, s.q_knee_rad = knee, s.q_ankle_rad = ankle;
  return s;
}

}  // namespace

TEST_CASE("The figure's model is the run's own leg") {
  const jumpsweep::RobotModel m = FigureModel(nlohmann::json{
      {"robot", "monoarticular"}, {"leg.thigh", 0.21}, {"leg.calf", 0.30}, {"leg.toe", 0.16}, {"leg.heel", 0.06},
      {"leg.start", "stable-squat"}});
  CHECK(m.variant == jumpsweep::Variant::kMonoarticular);
  CHECK(m.b_m == 0.21);
  CHECK(m.c_m == 0.30);
  const StickFigure f = StickFigureAt(m, Pose(0.06, m.d_m, 0, 0, 0, 0));
  CHECK(f.toe.x == doctest::Approx(0.22));
  CHECK(f.hip.z == doctest::Approx(m.d_m + 0.30 + 0.21));
}

TEST_CASE("The stick figure standing straight: ankle at d, knee at d + c, hip at d + c + b") {
  const jumpsweep::RobotModel m = FigureModel(nlohmann::json{{"robot", "biarticular"}});
  const StickFigure f = StickFigureAt(m, Pose(0.1, m.d_m, 0, 0, 0, 0));
  CHECK(f.heel.x == doctest::Approx(0.0));
  CHECK(f.heel.z == doctest::Approx(0.0));
  CHECK(f.toe.x == doctest::Approx(m.heel_m + m.toe_m));
  CHECK(f.toe.z == doctest::Approx(0.0));
  CHECK(f.ankle.z == doctest::Approx(m.d_m));
  CHECK(f.knee.z == doctest::Approx(m.d_m + m.c_m));
  CHECK(f.hip.z == doctest::Approx(m.d_m + m.c_m + m.b_m));
  CHECK(f.top.z == doctest::Approx(m.d_m + m.c_m + m.b_m + m.a_m));
  for (const Point2& p : {f.ankle, f.knee, f.hip, f.top}) CHECK(p.x == doctest::Approx(0.1));
  // The biarticular spring from f behind the knee (thigh frame) to f behind the ankle.
  CHECK(f.spring_from.x == doctest::Approx(0.1 - m.f_m));
  CHECK(f.spring_from.z == doctest::Approx(m.d_m + m.c_m));
  CHECK(f.spring_to.z == doctest::Approx(m.d_m));
}

TEST_CASE("The stick figure in the squat: the calf at -50 deg, knee forward of the ankle") {
  const jumpsweep::RobotModel m = FigureModel(nlohmann::json{{"robot", "conventional"}});
  const StickFigure f = StickFigureAt(m, Pose(0.1, m.d_m, 0, 1.919, -2.094, 0.873));
  const double calf = -0.873;  // alpha_calf = alpha_foot - q_ankle
  CHECK(f.knee.x == doctest::Approx(0.1 - m.c_m * std::sin(calf)));
  CHECK(f.knee.x > f.ankle.x);   // x forward: the knee over the toes
  CHECK(f.hip.x < f.knee.x);     // the thigh at +70 deg leans back
  CHECK(f.top.x > f.hip.x);      // the trunk at -40 deg leans forward
}

TEST_CASE("The stick figure's points are the engine's (heel, toe, link COMs)") {
  jumpsweep::RobotModel m = jumpsweep::MakeRobotModel(jumpsweep::MassSet{},
                                                      jumpsweep::Variant::kConventional, {});
  const double q[6] = {0.31, 0.42, 0.3, 1.2, -0.7, 0.5};
  jumpsweep::Vec6<double> qv, v = jumpsweep::Vec6<double>::Zero();
  for (int i = 0; i < 6; ++i) qv(i) = q[i];
  jumpsweep::Kinematics<double> kin;
  jumpsweep::ComputeKinematics(m, qv, v, &kin);
  const StickFigure f = StickFigureAt(m, Pose(q[0], q[1], q[2], q[3], q[4], q[5]));
  CHECK(f.heel.x == doctest::Approx(kin.heel.p(0)));
  CHECK(f.heel.z == doctest::Approx(kin.heel.p(1)));
  CHECK(f.toe.x == doctest::Approx(kin.toe.p(0)));
  CHECK(f.toe.z == doctest::Approx(kin.toe.p(1)));
  // Every link's COM lies midway along its segment (MODEL.md §2).
  const auto mid = [](const Point2& a, const Point2& b) { return Point2{(a.x + b.x) / 2, (a.z + b.z) / 2}; };
  const Point2 calf = mid(f.ankle, f.knee), thigh = mid(f.knee, f.hip), trunk = mid(f.hip, f.top);
  CHECK(calf.x == doctest::Approx(kin.com[jumpsweep::kCalf].p(0)));
  CHECK(calf.z == doctest::Approx(kin.com[jumpsweep::kCalf].p(1)));
  CHECK(thigh.x == doctest::Approx(kin.com[jumpsweep::kThigh].p(0)));
  CHECK(thigh.z == doctest::Approx(kin.com[jumpsweep::kThigh].p(1)));
  CHECK(trunk.x == doctest::Approx(kin.com[jumpsweep::kTrunk].p(0)));
  CHECK(trunk.z == doctest::Approx(kin.com[jumpsweep::kTrunk].p(1)));
}

TEST_CASE("Key frames: deepest crouch before take-off, apex after it") {
  std::vector<MotionSample> s(6);
  const double com_z[6] = {0.40, 0.30, 0.35, 0.50, 0.60, 0.55};
  for (int i = 0; i < 6; ++i) s[i].t_s = 0.005 * i, s[i].com_z_m = com_z[i];
  const KeyFrames k = FindKeyFrames(s, 0.015);
  CHECK(k.start == 0);
  CHECK(k.crouch == 1);
  CHECK(k.takeoff == 3);
  CHECK(k.apex == 4);
  CHECK(k.end == 5);
  CHECK(FindKeyFrames(s, NAN).takeoff == -1);
}

TEST_CASE("The animation: SMIL frames of the figure, the spring shown only while engaged") {
  const jumpsweep::RobotModel m = FigureModel(nlohmann::json{{"robot", "biarticular"}});
  std::vector<MotionSample> s;
  for (int i = 0; i < 11; ++i) {
    MotionSample p = Pose(0.1, m.d_m + 0.01 * i, 0, 0, -0.1 * i, 0);
    p.t_s = 0.005 * i, p.com_x_m = 0.1, p.com_z_m = 0.5 + 0.01 * i;
    p.f_heel_n_N = i < 5 ? 20 : 0, p.f_toe_n_N = i < 6 ? 30 : 0;
    p.spring_engaged = i >= 3 && i < 6;
    s.push_back(p);
  }
  const std::string svg = MotionAnimation(m, s);
  CAPTURE(svg);
  CHECK(svg.find("<svg class=\"motion\"") == 0);
  CHECK(svg.find("<script") == std::string::npos);
  const size_t a = svg.find("attributeName=\"points\"");
  REQUIRE(a != std::string::npos);
  const size_t v = svg.find("values=\"", a) + 8;
  const std::string values = svg.substr(v, svg.find('"', v) - v);
  CHECK(std::count(values.begin(), values.end(), ';') == 10);  // 11 frames
  CHECK(svg.find("calcMode=\"discrete\" values=\"0;1;0\" keyTimes=\"0;0.3;0.6\"") != std::string::npos);
  CHECK(svg.find("dur=\"0.25s\"") != std::string::npos);  // 0.05 s at 1/5 speed
  // A conventional robot has no spring to draw.
  CHECK(MotionAnimation(FigureModel(nlohmann::json{{"robot", "conventional"}}), s).find("m-spring") == std::string::npos);
  CHECK(svg.find("m-spring") != std::string::npos);
}

TEST_CASE("The timeline's torque bound: the box, or the linear motor's line when driving") {
  CHECK(TorqueBound(20, false, 0, 15, 10) == 20);
  CHECK(TorqueBound(20, true, 40, 15, 10) == doctest::Approx(15));   // driving at omega_0 / 4
  CHECK(TorqueBound(20, true, 40, -15, -20) == doctest::Approx(10)); // driving backwards
  CHECK(TorqueBound(20, true, 40, -15, 10) == 20);                   // braking: tau_s
  CHECK(TorqueBound(20, true, 40, 15, 50) == 0);                     // past the no-load speed
}

TEST_CASE("The film strip: five frames with a take-off, four without") {
  const jumpsweep::RobotModel m = FigureModel(nlohmann::json{{"robot", "conventional"}});
  std::vector<MotionSample> s;
  for (int i = 0; i < 5; ++i) {
    MotionSample p = Pose(0.1, m.d_m, 0, 0, -0.1 * i, 0);
    p.t_s = 0.005 * i, p.com_x_m = 0.1, p.com_z_m = i == 4 ? NAN : 0.5 - 0.01 * i;  // a NULL COM
    s.push_back(p);
  }
  const auto count = [](const std::string& html, const std::string& what) {
    size_t n = 0;
    for (size_t p = html.find(what); p != std::string::npos; p = html.find(what, p + 1)) ++n;
    return n;
  };
  const std::string with = MotionFilmStrip(m, s, FindKeyFrames(s, 0.01));
  CHECK(count(with, "<figure class=\"frame\">") == 5);
  CHECK(with.find("take-off, t = 0.010 s") != std::string::npos);
  CHECK(with.find("nan") == std::string::npos);
  const std::string without = MotionFilmStrip(m, s, FindKeyFrames(s, NAN));
  CHECK(count(without, "<figure class=\"frame\">") == 4);
  CHECK(without.find("take-off") == std::string::npos);
  const std::string anim = MotionAnimation(m, s);
  CHECK(anim.find("nan") == std::string::npos);
  // The COM dot holds its last position over a step without a COM.
  CHECK(anim.find("attributeName=\"cy\" dur=\"0.1s\" repeatCount=\"indefinite\" "
                  "values=\"-500;-490;-480;-470;-470\"") != std::string::npos);
}
