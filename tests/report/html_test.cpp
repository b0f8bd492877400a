// The HTML report's pieces: escaping, a grid's cells with their run links,
// the run page's data (the series coding, the figure's data, the data
// block), the stick figure, the shared assets.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "engine/dynamics/kinematics.h"
#include "engine/report/html_codesign.h"
#include "engine/report/html_compare.h"
#include "engine/report/html_heat_map.h"
#include "engine/report/html_motion.h"
#include "engine/report/html_page.h"
#include "engine/report/html_phase_timeline.h"
#include "engine/report/embedded.h"
#include "engine/report/html_run_data.h"
#include "engine/report/html_text.h"

using namespace jumpsweep::report;

TEST_CASE("HtmlEscape escapes markup and quotes") {
  CHECK(HtmlEscape("a<b & \"c\" 'd'>") == "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
  CHECK(HtmlEscape("θ0=-90°") == "θ0=-90°");
}

namespace {

// The decoder of assets/report.js, repeated: EncodeSeries' {"e", "d"} back to values.
std::vector<double> Decode(const nlohmann::json& s) {
  const std::string digits = kSeriesDigits;
  const int e = s["e"].get<int>();
  std::vector<double> out;
  long long q = 0, z = 0, bit = 1;
  bool run = false;
  for (char c : s["d"].get<std::string>()) {
    if (c == '.') {
      out.push_back(NAN);
      continue;
    }
    if (c == '~') {
      run = true;
      continue;
    }
    const long long v = static_cast<long long>(digits.find(c));
    REQUIRE(v >= 0);
    z += (v & 31) * bit;
    if (v >= 32) {
      bit *= 32;
      continue;
    }
    if (run) {
      for (long long i = 0; i < z; ++i) out.push_back(q * std::pow(10.0, e));
    } else {
      q += z % 2 ? -(z + 1) / 2 : z / 2;
      out.push_back(q * std::pow(10.0, e));
    }
    z = 0, bit = 1, run = false;
  }
  return out;
}

}  // namespace

TEST_CASE("EncodeSeries keeps 4 significant digits of the peak, steps coded short") {
  std::vector<double> y;
  for (int k = 0; k < 101; ++k) y.push_back(1.919 * std::cos(0.05 * k) - 0.0004 * k);
  const nlohmann::json s = EncodeSeries(y);
  CHECK(s["e"] == -3);  // peak 1.919: 4 digits are 0.001
  const std::vector<double> back = Decode(s);
  REQUIRE(back.size() == y.size());
  for (size_t k = 0; k < y.size(); ++k) CHECK(std::fabs(back[k] - y[k]) <= 0.0005 + 1e-12);
  CHECK(s["d"].get<std::string>().size() < 2 * y.size());  // a smooth series: < 2 characters a step
  // Negative and large steps, and a step of exactly 32 (a continued character).
  const std::vector<double> jumps = {0, -1, 31, 63, -4096, 17};
  CHECK(Decode(EncodeSeries(jumps)) == jumps);
}

TEST_CASE("EncodeSeries: gaps, whole numbers, zero runs, exact coarser steps") {
  // A NULL sample is ".", the running value holds over it.
  const nlohmann::json g = EncodeSeries({1.5, NAN, 1.5, 2.0});
  const std::vector<double> gb = Decode(g);
  REQUIRE(gb.size() == 4);
  CHECK(std::isnan(gb[1]));
  CHECK(gb[2] == doctest::Approx(1.5));
  CHECK(gb[3] == doctest::Approx(2.0));
  CHECK(g["d"].get<std::string>().find('.') != std::string::npos);
  // Whole numbers (spring_engaged): e = 0; a run of zero steps is "~" and its length.
  const nlohmann::json w = EncodeSeries({0, 0, 0, 0, 0, 0, 1, 1, 0});
  CHECK(w["e"] == 0);
  CHECK(w["d"] == "~GCAB");  // 6 zero steps, +1, one zero step, -1
  CHECK(Decode(w) == std::vector<double>{0, 0, 0, 0, 0, 0, 1, 1, 0});
  CHECK(EncodeSeries(std::vector<double>(101, 0.0))["d"] == "~lD");  // 101 zeros in 3 characters
  // A time axis of 5 ms steps is exact in ms: e = -3, not 4 digits of 0.5 s (-4).
  std::vector<double> t;
  for (int k = 0; k <= 100; ++k) t.push_back(0.005 * k);
  const nlohmann::json ts = EncodeSeries(t);
  CHECK(ts["e"] == -3);
  const std::vector<double> tb = Decode(ts);
  for (size_t k = 0; k < t.size(); ++k) CHECK(tb[k] == doctest::Approx(t[k]));
  CHECK(EncodeSeries({NAN, NAN})["d"] == "..");
}

TEST_CASE("A run's data file calls jumpsweepRun with its data, any text in it kept") {
  const nlohmann::json data{{"key", "0123456789ab"}, {"note", "</script><script>alert(1)"}};
  const std::string js = RunDataFile(data);
  const std::string head = "jumpsweepRun(", tail = ");\n";
  REQUIRE(js.size() > head.size() + tail.size());
  CHECK(js.substr(0, head.size()) == head);
  CHECK(js.substr(js.size() - tail.size()) == tail);
  CHECK(nlohmann::json::parse(js.substr(head.size(), js.size() - head.size() - tail.size())) == data);
}

TEST_CASE("A run's label: task, robot, its spring unless conventional, masses, co-design, seed") {
  CHECK(RunLabel({{"task", "vertical"}, {"robot", "conventional"}, {"masses", "paper"},
                  {"spring.stiffness", 10000.0}, {"spring.activation_angle_deg", -90.0}, {"seed", 0}}) ==
        "vertical conventional");
  CHECK(RunLabel({{"task", "broad"}, {"robot", "biarticular"}, {"masses", "II"}, {"spring.stiffness", 5000.0},
                  {"spring.activation_angle_deg", -80.0}, {"seed", 2},
                  {"design", {{"spring.stiffness", {0, 50000}}}}}) ==
        "broad biarticular masses II co-design seed 2");
  CHECK(RunLabel({{"task", "vertical"}, {"robot", "biarticular"}, {"spring.stiffness", 5000.0},
                  {"spring.activation_angle_deg", -80.0}, {"design", {{"masses", {0.2, 3}}}}}) ==
        "vertical biarticular k=5000 θ0=-80 co-design");
  CHECK(RunLabel(nullptr).empty());
}

namespace {

std::string RunKey(char c) { return std::string(64, c); }

// A cell of `run` showing `m` metres beside no paper value.
Cell At(const std::string& run, double m = 0.3) {
  return {Entry::Metres(m), Entry::NotAvailable(), run};
}

}  // namespace

TEST_CASE("Comparison groups: each row and column with two or more distinct runs, once") {
  // Table III's shape: a value row and a time row of the same three runs.
  Grid t3;
  t3.title = "Table III";
  t3.columns = {"Conventional", "Mono", "Bi"};
  t3.row_labels = {"Maximum jump height (m)", "Optimization time"};
  for (int r = 0; r < 2; ++r) {
    t3.cells.push_back({At(RunKey('a')), At(RunKey('b')), At(RunKey('c'))});
  }
  const std::vector<CompareGroup> g3 = CompareGroups(t3, "table3");
  REQUIRE(g3.size() == 1);  // the time row repeats the runs; a column has one run
  CHECK(g3[0].name == "table3-row1");
  CHECK(g3[0].keys == std::vector<std::string>{RunKey('a'), RunKey('b'), RunKey('c')});
  CHECK(g3[0].link == "row Maximum jump height (m)");

  // A 2 x 2 map with a "Best" row and a missing cell: rows and columns, the missing run left out.
  Grid t4;
  t4.title = "Table IV";
  t4.corner = "θ0";
  t4.columns = {"k=5000", "k=10000"};
  t4.row_labels = {"-90", "-100", "Best θ0"};
  t4.cells = {{At(RunKey('a')), At(RunKey('b'))},
              {{Entry::Without(Entry::Kind::kMissing), Entry::NotAvailable(), ""}, At(RunKey('d'))},
              {{Entry::Best("-90", 0.3), Entry::NotAvailable(), RunKey('a')},
               {Entry::Best("-100", 0.3), Entry::NotAvailable(), RunKey('d')}}};
  const std::vector<CompareGroup> g4 = CompareGroups(t4, "table4");
  std::vector<std::string> names;
  for (const auto& g : g4) names.push_back(g.name);
  CHECK(names == std::vector<std::string>{"table4-row1", "table4-col2"});
  CHECK(g4[0].title == "Table IV, row θ0 -90");
  CHECK(g4[1].keys == std::vector<std::string>{RunKey('b'), RunKey('d')});

  const std::string links = CompareLinksHtml(g4);
  CHECK(links.find("<a href=\"compare/table4-row1.html\">row θ0 -90</a> (2)") != std::string::npos);
  CHECK(CompareLinksHtml({}).empty());
  const std::string page = RenderComparePage(g4[1]);
  CHECK(page.find("<div id=\"compare\" data-runs=\"bbbbbbbbbbbb,dddddddddddd\"></div>") != std::string::npos);
  CHECK(page.find("<script src=\"../assets/report.js\"></script>") != std::string::npos);
  CHECK(RenderChosenComparePage().find("data-runs=\"\"") != std::string::npos);
}

TEST_CASE("A co-design winner's design in its keys' units") {
  CHECK(DesignHtml({{"spring.activation_angle_deg", -87.54321}, {"spring.stiffness", 12000.0},
                    {"masses.trunk", 2.5}, {"spring.r_knee", 0.03}}) ==
        "masses.trunk 2.5 kg, spring.activation_angle_deg -87.5432 deg, spring.r_knee 0.03 m, "
        "spring.stiffness 12000 N/m");
  CHECK(DesignHtml(nullptr).empty());
}

TEST_CASE("The report's assets are built in: a style sheet and a script, nothing fetched") {
  std::vector<std::string> names;
  for (const auto& [name, text] : BuiltInReportAssets()) {
    names.push_back(name);
    CAPTURE(name);
    CHECK(!text.empty());
    CHECK(text.find("http:") == std::string::npos);
    CHECK(text.find("https:") == std::string::npos);
    CHECK(text.find("fetch(") == std::string::npos);
    CHECK(text.find("XMLHttpRequest") == std::string::npos);
    CHECK(text.find("@import") == std::string::npos);
  }
  CHECK(names == std::vector<std::string>{"report.css", "report.js"});
}

TEST_CASE("A page links the shared style sheet from its folder") {
  CHECK(HtmlPage("t", "<p>x</p>\n", "").find("<link rel=\"stylesheet\" href=\"assets/report.css\">") !=
        std::string::npos);
  CHECK(HtmlPage("t", "", "../").find("href=\"../assets/report.css\"") != std::string::npos);
  CHECK(HtmlPage("t", "", "").find("<style") == std::string::npos);
}

TEST_CASE("GridHtml links cells with a run and marks the rest") {
  Grid g;
  g.title = "T";
  g.corner = "c";
  g.columns = {"a", "b"};
  g.row_labels = {"r"};
  const std::string key = "0123456789ab" + std::string(52, 'c');  // a run key: 64 hex digits
  g.cells = {{{Entry::Metres(0.3), Entry::Metres(0.25), key},
              {Entry::Without(Entry::Kind::kMissing), Entry::Metres(0.1), ""}}};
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
  g.cells = {{At("<svg onload=" + std::string(52, 'a'))}};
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

TEST_CASE("The figure's data: the leg, the spring's end, the motion's extent with the ground") {
  const jumpsweep::RobotModel m = FigureModel(nlohmann::json{{"robot", "biarticular"}});
  std::vector<MotionSample> s;
  for (int i = 0; i < 11; ++i) {
    MotionSample p = Pose(0.1, m.d_m + 0.01 * i, 0, 0, -0.1 * i, 0);
    p.t_s = 0.005 * i, p.com_x_m = 0.1, p.com_z_m = 0.5 + 0.01 * i;
    s.push_back(p);
  }
  const nlohmann::json d = MotionData(m, s, FindKeyFrames(s, 0.02));
  CAPTURE(d.dump());
  CHECK(d["spring"] == "thigh");
  CHECK(d["n"] == 11);
  CHECK(d["slow_motion"] == kSlowMotion);
  CHECK(d["leg_m"]["c"] == m.c_m);
  CHECK(d["keys"]["takeoff"] == 4);
  // Every figure point of every step lies in the extent (mm), the ground z = 0 too.
  // The extent is that of every figure point and the COM over the motion, mm.
  const auto& e = d["extent_mm"];
  double x0 = INFINITY, x1 = -INFINITY, z1 = 0;
  for (const MotionSample& p : s) {
    const StickFigure f = StickFigureAt(m, p);
    for (const Point2& q : {f.heel, f.toe, f.ankle, f.knee, f.hip, f.top, Point2{p.com_x_m, p.com_z_m}}) {
      x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), z1 = std::max(z1, q.z);
    }
  }
  CHECK(e[0] == std::lround(x0 * 1000));
  CHECK(e[1] == std::lround(x1 * 1000));
  CHECK(e[2] == 0);  // the ground: the feet never go below it here
  CHECK(e[3] == std::lround(z1 * 1000));
  CHECK(MotionData(FigureModel(nlohmann::json{{"robot", "conventional"}}), s, FindKeyFrames(s, NAN))["spring"].is_null());
  CHECK(MotionData(FigureModel(nlohmann::json{{"robot", "monoarticular"}}), s, FindKeyFrames(s, NAN))["spring"] == "calf");
  CHECK(MotionData(m, {s[0]}, FindKeyFrames({s[0]}, NAN)).is_null());  // one step: nothing to draw
}

TEST_CASE("The timeline's torque bound: the box, or the linear motor's line when driving") {
  CHECK(TorqueBound(20, false, 0, 15, 10) == 20);
  CHECK(TorqueBound(20, true, 40, 15, 10) == doctest::Approx(15));   // driving at omega_0 / 4
  CHECK(TorqueBound(20, true, 40, -15, -20) == doctest::Approx(10)); // driving backwards
  CHECK(TorqueBound(20, true, 40, -15, 10) == 20);                   // braking: tau_s
  CHECK(TorqueBound(20, true, 40, 15, 50) == 0);                     // past the no-load speed
}

TEST_CASE("The figure's data without a jump or with a missing COM") {
  const jumpsweep::RobotModel m = FigureModel(nlohmann::json{{"robot", "conventional"}});
  std::vector<MotionSample> s;
  for (int i = 0; i < 5; ++i) {
    MotionSample p = Pose(0.1, m.d_m, 0, 0, -0.1 * i, 0);
    p.t_s = 0.005 * i, p.com_x_m = 0.1, p.com_z_m = i == 4 ? NAN : 0.5 - 0.01 * i;  // a NULL COM
    s.push_back(p);
  }
  const nlohmann::json with = MotionData(m, s, FindKeyFrames(s, 0.01));
  CHECK(with["keys"]["takeoff"] == 2);
  const std::string text = with.dump();
  CHECK(text.find("null") == text.rfind("null"));  // the spring's end, nothing else
  CHECK(text.find("nan") == std::string::npos);
  const nlohmann::json without = MotionData(m, s, FindKeyFrames(s, NAN));
  CHECK(without["keys"]["takeoff"] == -1);  // the film strip leaves take-off out
  for (const auto& v : without["extent_mm"]) CHECK(v.is_number_integer());
}

TEST_CASE("A heat map colours a run's value in m as its cell shows it, never a mark or a time") {
  Grid g;
  g.title = "T";
  g.columns = {"a", "b", "c"};
  g.row_labels = {"r", "s", "Best"};
  Cell not_performed = At(RunKey('b'), 0.40004);  // shows 0.4000: still the engine's value
  not_performed.engine.not_performed = true;
  g.cells = {{At(RunKey('a'), 0.2), not_performed,
              {Entry::Without(Entry::Kind::kFailed), Entry::NotAvailable(), RunKey('c')}},
             {{Entry::Number(99, Unit::kSecond, 1), Entry::NotAvailable(), RunKey('d')},
              At(RunKey('e'), 0.3), {Entry::Metres(0.9), Entry::NotAvailable(), ""}},
             {{Entry::Best("r", 0.9), Entry::NotAvailable(), RunKey('a')}, At(""), At("")}};
  const std::string html = GridHeatMap(g);
  CAPTURE(html);
  CHECK(html.find("(white 0.2000, blue 0.4000;") != std::string::npos);
  CHECK(html.find("<td class=\"best\" title=\"the best cell\" style=\"background:#4187ff\"><a "
                  "href=\"runs/bbbbbbbbbbbb.html\">0.4000 (not performed)</a></td>") != std::string::npos);
  CHECK(html.find("style=\"background:#ffffff\"><a href=\"runs/aaaaaaaaaaaa.html\">0.2000</a>") !=
        std::string::npos);
  CHECK(html.find("style=\"background:#ddd\"><a href=\"runs/cccccccccccc.html\">failed</a>") !=
        std::string::npos);
  CHECK(html.find("style=\"background:#ddd\"><a href=\"runs/dddddddddddd.html\">99.0 s</a>") !=
        std::string::npos);
  CHECK(html.find("0.9000") == std::string::npos);  // a cell without a run, and the Best row
}
