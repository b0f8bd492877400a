// Paper-comparison reports on a small hand-made database.
#include "engine/report/report.h"

#include "engine/report/html_page.h"

#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "engine/spec/run_spec.h"
#include "engine/store/results.h"
#include "engine/store/run_queue.h"
#include "engine/store/store.h"
#include "tests/report/report_fixture.h"
#include "tests/temp_dir.h"

using namespace jumpsweep;
using namespace jumpsweep::report_test;
namespace fs = std::filesystem;

namespace {

struct TempDir : jumpsweep::testing::TempDir {
  TempDir() : jumpsweep::testing::TempDir("report_test") {}
};

const std::string kSweeps = JUMPSWEEP_SWEEPS_DIR;

nlohmann::json PaperValues() {
  std::ifstream in(JUMPSWEEP_REPORTS_DIR "/paper_values.json");
  REQUIRE(in);
  return nlohmann::json::parse(in);
}


// Table III: conventional ok (0.1100 m), monoarticular infeasible (0.1777 m,
// must not be shown), biarticular pending (missing). Table IV: one ok cell
// (-100 deg, 5000 N/m, 0.1333 m) and one failed cell (-70 deg, 5000 N/m).
struct Fixture {
  TempDir dir;
  std::string db = (dir.path / "r.db").string();
  Fixture() {
    store::Store s = store::Store::Open(db);
    const auto conv = Run({{"robot", "conventional"}});
    const auto mono = Run({{"robot", "monoarticular"}, {"spring.stiffness", 10000},
                           {"spring.activation_angle_deg", -90}});
    const auto bi = Run({{"robot", "biarticular"}, {"spring.stiffness", 10000},
                         {"spring.activation_angle_deg", -90}});
    const auto t4_ok = Run({{"robot", "biarticular"}, {"spring.stiffness", 5000},
                            {"spring.activation_angle_deg", -100}});
    const auto t4_failed = Run({{"robot", "biarticular"}, {"spring.stiffness", 5000},
                                {"spring.activation_angle_deg", -70}});
    store::RunQueue(s).RegisterSweep("paper", "test", "", {conv, mono, bi, t4_ok, t4_failed});
    const std::vector<std::pair<std::string, RunResult>> done = {
        {conv.first, Result("ok", 0.11, 12.5)},
        {mono.first, Result("infeasible", 0.1777, 9.0)},
        {t4_ok.first, Result("ok", 0.1333, 3.0)},
        {t4_failed.first, Result("failed", 0.1888, 1.0)}};
    for (const auto& [key, result] : done) {
      REQUIRE(store::RunQueue(s).ClaimRun({key}, false, "host", 1, 60.0) == key);
      store::Results(s).Write(key, result, "test-engine 9.9", "abc", "");
    }
  }
};

}  // namespace

TEST_CASE("Table III in markdown: values, marks, ratio, settings") {
  Fixture f;
  store::Store s = store::Store::Open(f.db, true);
  const store::ReportReads reads(s);
  const std::string md =
      report::RenderReport(reads, "table3", "md", PaperValues(), kSweeps, "reporter 1.0");
  CAPTURE(md);
  CHECK(md.find("Table III") != std::string::npos);
  CHECK(md.find("| Maximum jump height (m) | 0.1100 (paper 0.1230) |") != std::string::npos);
  CHECK(md.find("infeasible (paper 0.1294)") != std::string::npos);
  CHECK(md.find("missing (paper 0.1509)") != std::string::npos);
  CHECK(md.find("0.1777") == std::string::npos);  // the infeasible run's height is never shown
  CHECK(md.find("12.5 s (paper 38.7 min)") != std::string::npos);
  CHECK(md.find("infeasible (paper 38.05 min)") != std::string::npos);
  CHECK(md.find("missing (paper 37.79 min)") != std::string::npos);
  CHECK(md.find("Ratio biarticular/conventional (height): engine n/a (biarticular missing), "
                "paper 1.2268") != std::string::npos);
  CHECK(md.find("Ratio monoarticular/conventional (height): engine n/a (monoarticular "
                "infeasible), paper 1.0520") != std::string::npos);
  CHECK(md.find("search.evaluations 16000, search.polish 4, starts 3, solver.max_iterations 100, "
                "solver.function_tolerance 1e-06") != std::string::npos);
  CHECK(md.find("Value: each cell is the best task performance") != std::string::npos);
  CHECK(md.find("test-engine 9.9") != std::string::npos);
  CHECK(md.find("reporter 1.0") != std::string::npos);
}

TEST_CASE("Table III in csv and tex") {
  Fixture f;
  store::Store s = store::Store::Open(f.db, true);
  const store::ReportReads reads(s);
  const std::string csv = report::RenderReport(reads, "table3", "csv", PaperValues(), kSweeps, "r");
  CAPTURE(csv);
  CHECK(csv.find("Maximum jump height (m),0.1100,0.1230,infeasible,0.1294,missing,0.1509\n") !=
        std::string::npos);
  CHECK(csv.find("Conventional engine,Conventional paper") != std::string::npos);
  const std::string tex = report::RenderReport(reads, "table3", "tex", PaperValues(), kSweeps, "r");
  CAPTURE(tex);
  CHECK(tex.find("\\begin{tabular}") != std::string::npos);
  CHECK(tex.find("\\end{tabular}") != std::string::npos);
  CHECK(tex.find("missing (paper 0.1509)") != std::string::npos);
  CHECK(tex.find("0.1777") == std::string::npos);
  CHECK(tex.find("(k=10000, $\\theta_0$=-90$^\\circ$)") != std::string::npos);
  CHECK(tex.find("θ") == std::string::npos);
}

TEST_CASE("Table IV: grid layout, failed mark, best angle per stiffness") {
  Fixture f;
  store::Store s = store::Store::Open(f.db, true);
  const store::ReportReads reads(s);
  const std::string md = report::RenderReport(reads, "table4", "md", PaperValues(), kSweeps, "r");
  CAPTURE(md);
  CHECK(md.find("| Activation angle (°) | k=5000 | k=10000 | k=15000 |") != std::string::npos);
  CHECK(md.find("| -70 | failed (paper 0.0758) | missing (paper 0.0753) | missing (paper 0.0997) |") !=
        std::string::npos);
  CHECK(md.find("| -100 | 0.1333 (paper 0.1503) |") != std::string::npos);
  CHECK(md.find("0.1888") == std::string::npos);
  CHECK(md.find("| Best θ0 (°) per k | -100 at 0.1333, of 1/5 (paper -100 at 0.1503) | "
                "n/a (no ok cell) (paper -90 at 0.1509) |") != std::string::npos);
  CHECK(md.find("Cells: ok 1 infeasible 0 failed 1 missing 13") != std::string::npos);
}

TEST_CASE("Tables V-VIII and all render; bad names throw") {
  Fixture f;
  store::Store s = store::Store::Open(f.db, true);
  const store::ReportReads reads(s);
  const nlohmann::json paper = PaperValues();
  const std::string all = report::RenderAll(reads, "md", paper, kSweeps, "r");
  for (const char* t : {"Table III", "Table IV", "Table V:", "Table VI", "Table VII", "Table VIII"}) {
    CHECK(all.find(t) != std::string::npos);
  }
  CHECK(all.find("| Foot | 0.4 (paper 0.4) | 0.4 (paper 0.4) | 1.1 (paper 1.1) | 2 (paper 2) | "
                 "1.4 (paper 1.4) |") != std::string::npos);
  CHECK(all.find("| II | missing (paper 0.0753) | missing (paper 0.1921) | "
                 "n/a (biarticular missing) (paper 2.5511) |") != std::string::npos);
  CHECK(all.find("missing (paper 0.5695)") != std::string::npos);
  CHECK(all.find("Best k (N/m) per θ0") != std::string::npos);
  CHECK_THROWS_AS(report::RenderReport(reads, "table9", "md", paper, kSweeps, "r"),
                  std::invalid_argument);
  CHECK_THROWS_AS(report::RenderReport(reads, "table3", "html", paper, kSweeps, "r"),
                  std::invalid_argument);
}

TEST_CASE("a table's cells and axes are its sweep file's runs") {
  Fixture f;
  store::Store s = store::Store::Open(f.db, true);
  const store::ReportReads reads(s);
  const nlohmann::json paper = PaperValues();
  // A sweeps folder whose Table IV has other stiffnesses and angles, whose
  // Table VII has two mass sets and whose Table III has no monoarticular robot.
  TempDir sweeps;
  for (const char* name : {"table5.json", "table8.json"}) {
    fs::copy_file(kSweeps + "/" + name, sweeps.path / name);
  }
  auto write = [&](const char* name, const char* text) { std::ofstream(sweeps.File(name)) << text; };
  write("table4.json", R"({"name": "table4", "base": {"robot": "biarticular"},
    "grid": {"spring.activation_angle_deg": [-100, -60], "spring.stiffness": [5000, 20000]}})");
  write("table7.json", R"({"name": "table7", "grid": {"masses": ["V", "II"]},
    "cases": [{"robot": "conventional"}, {"robot": "biarticular"}]})");
  write("table3.json", R"({"name": "table3", "cases": [{"robot": "conventional"},
    {"robot": "biarticular", "spring.stiffness": 10000, "spring.activation_angle_deg": -90}]})");
  const std::string dir = sweeps.path.string();

  const std::string t4 = report::RenderReport(reads, "table4", "md", paper, dir, "r");
  CAPTURE(t4);
  CHECK(t4.find("| Activation angle (°) | k=5000 | k=20000 |\n") != std::string::npos);
  CHECK(t4.find("| -100 | 0.1333 (paper 0.1503) | missing (paper n/a) |") != std::string::npos);
  CHECK(t4.find("| -60 | missing (paper n/a) | missing (paper n/a) |") != std::string::npos);
  CHECK(t4.find("| -70 |") == std::string::npos);
  CHECK(t4.find("Cells: ok 1 infeasible 0 failed 0 missing 3") != std::string::npos);

  const std::string t6 = report::RenderReport(reads, "table6", "md", paper, dir, "r");
  CHECK(t6.find("| Link | V | II |\n") != std::string::npos);
  const std::string t7 = report::RenderReport(reads, "table7", "md", paper, dir, "r");
  CHECK(t7.find("| Link masses set | Conventional robot | Biarticulated robot (k=10000, θ0=-90°) | "
                "Ratio biarticular/conventional |") != std::string::npos);
  CHECK(t7.find("| V | missing (paper 0.0755) |") < t7.find("| II | missing (paper 0.0753) |"));
  CHECK(t7.find("| I |") == std::string::npos);

  const std::string t3 = report::RenderReport(reads, "table3", "md", paper, dir, "r");
  CHECK(t3.find("|  | Conventional | Bi-articulated (k=10000, θ0=-90°) |\n") != std::string::npos);
  CHECK(t3.find("monoarticular") == std::string::npos);

  // A grid with a hole has no table layout; a missing sweep file is bad input.
  write("table4.json", R"({"name": "table4", "base": {"robot": "biarticular"},
    "cases": [{"spring.stiffness": 5000, "spring.activation_angle_deg": -70},
              {"spring.stiffness": 10000, "spring.activation_angle_deg": -80}]})");
  CHECK_THROWS_WITH_AS(report::RenderReport(reads, "table4", "md", paper, dir, "r"),
                       doctest::Contains("no run for (-70, 10000)"), SpecError);
  CHECK_THROWS_AS(report::RenderReport(reads, "table8", "md", paper, dir + "/nowhere", "r"),
                  SpecError);
}

TEST_CASE("HTML report: cells link their runs, a page per run, marks and reasons") {
  Fixture f;
  store::Store s = store::Store::Open(f.db, true);
  const fs::path out = f.dir.path / "html";
  const report::HtmlReportStats stats =
      report::WriteHtmlReport(s, out.string(), PaperValues(), kSweeps, "reporter 1.0");
  CHECK(stats.runs == 5);
  std::ifstream in(out / "index.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CAPTURE(html);
  const std::string conv = Run({{"robot", "conventional"}}).first.substr(0, 12);
  CHECK(html.find("<a href=\"runs/" + conv + ".html\"><span class=\"engine\">0.1100</span></a> "
                  "<span class=\"paper\">(paper <span class=\"paper-value\">0.1230</span>)") !=
        std::string::npos);
  CHECK(html.find("<span class=\"engine mark\">infeasible</span>") != std::string::npos);
  CHECK(html.find("0.1777") == std::string::npos);  // the infeasible height is never shown
  CHECK(html.find("trunk angle 12 deg &gt; 10 deg") != std::string::npos);  // the reason
  CHECK(html.find("test-engine 9.9") != std::string::npos);                // provenance
  CHECK(html.find("class=\"heat\"") != std::string::npos);
  // Each heat map with a number in it outlines its best cell and has a
  // colour scale in m (a map with none, here one, has neither).
  const auto count = [&](const std::string& what) {
    size_t n = 0;
    for (size_t at = html.find(what); at != std::string::npos; at = html.find(what, at + 1)) ++n;
    return n;
  };
  CHECK(count("<table class=\"heat\">") >= 1);
  size_t with_numbers = 0;  // heat maps with a coloured (numeric) cell: not only grey #ddd
  for (size_t at = html.find("<table class=\"heat\">"); at != std::string::npos;
       at = html.find("<table class=\"heat\">", at + 1)) {
    const std::string table = html.substr(at, html.find("</table>", at) - at);
    for (size_t c = table.find("background:#"); c != std::string::npos; c = table.find("background:#", c + 1)) {
      if (table.compare(c, 15, "background:#ddd") != 0) {
        ++with_numbers;
        break;
      }
    }
  }
  CHECK(with_numbers >= 1);
  CHECK(count("class=\"best\"") == with_numbers);
  CHECK(count("<div class=\"heat-scale\">") == with_numbers);
  CHECK(html.find(" m</span><span class=\"bar\"></span>") != std::string::npos);
  for (const auto& e : fs::directory_iterator(out / "runs")) CHECK(fs::file_size(e.path()) > 0);
  CHECK(fs::exists(out / "runs" / (conv + ".html")));
}

TEST_CASE("HTML report: All runs shows a broad run's distance, not its height") {
  TempDir dir;
  const std::string db = (dir.path / "b.db").string();
  const auto broad = Run({{"robot", "conventional"}, {"task", "broad"}});
  {
    store::Store s = store::Store::Open(db);
    store::RunQueue(s).RegisterSweep("broad", "test", "", {broad});
    RunResult r = Result("ok", 0.0222, 1.0);  // the jump height ...
    r.summary.jump_distance_m = 0.6273;       // ... and the distance, the task's performance
    r.summary.performance = 0.6273;
    REQUIRE(store::RunQueue(s).ClaimRun({broad.first}, false, "host", 1, 60.0) == broad.first);
    store::Results(s).Write(broad.first, r, "test-engine 9.9", "abc", "");
  }
  store::Store s = store::Store::Open(db, true);
  const fs::path out = dir.path / "html";
  report::WriteHtmlReport(s, out.string(), PaperValues(), kSweeps, "r");
  std::ifstream in(out / "index.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string row = "<td>broad</td><td>conventional</td><td class=\"value\">";
  const size_t at = html.find(row);
  REQUIRE(at != std::string::npos);
  CHECK(html.substr(at + row.size(), 6) == "0.6273");
}
