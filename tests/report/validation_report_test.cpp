// The validation tables find their cells as the paper tables do: the cells
// of the table's sweep file, each the run the paper table shows.
#include "engine/report/validation_report.h"

#include <doctest/doctest.h>

#include <fstream>

#include "engine/report/paper_tables.h"
#include "engine/spec/run_spec.h"
#include "engine/store/results.h"
#include "engine/store/run_queue.h"
#include "engine/store/store.h"
#include "engine/store/validations.h"
#include "tests/report/report_fixture.h"
#include "tests/temp_dir.h"

using namespace jumpsweep;
using namespace jumpsweep::report_test;

namespace {

const std::string kSweeps = JUMPSWEEP_SWEEPS_DIR;


// Table III's cells: conventional ok (0.1100 m) and validated at h against
// 0.1000 m (so stale), monoarticular infeasible; the biarticular cell has
// only a robust run, which is no cell's run.
struct Fixture {
  jumpsweep::testing::TempDir dir{"validation_report_test"};
  std::string db = (dir.path / "v.db").string();
  std::string conv, mono, robust;
  Fixture() {
    store::Store s = store::Store::Open(db);
    const auto c = Run({{"robot", "conventional"}});
    const auto m = Run({{"robot", "monoarticular"}, {"spring.stiffness", 10000},
                        {"spring.activation_angle_deg", -90}});
    const auto r = Run({{"robot", "biarticular"}, {"spring.stiffness", 10000},
                        {"spring.activation_angle_deg", -90}, {"robust", {"friction=0.4"}}});
    conv = c.first, mono = m.first, robust = r.first;
    store::RunQueue(s).RegisterSweep("paper", "test", "", {c, m, r});
    for (const auto& [key, result] : {std::pair{conv, Result("ok", 0.11)},
                                      std::pair{mono, Result("infeasible", 0.2)},
                                      std::pair{robust, Result("ok", 0.3)}}) {
      REQUIRE(store::RunQueue(s).ClaimRun({key}, false, "host", 1, 60.0) == key);
      store::Results(s).Write(key, result, "test-engine 9.9", "abc", "");
    }
    RunValidation v;
    v.key = conv;
    v.source_performance_m = 0.10;
    v.comparison_performance_m = 0.10;
    ValidationRow nominal;
    nominal.scenario = "nominal";
    nominal.ok = true;
    nominal.performance_m = 0.1111;
    nominal.feasible = true;
    v.rows.push_back(nominal);
    store::Validations(s).Write(v, "test-engine 9.9", "abc");
  }
};

}  // namespace

TEST_CASE("a validation table's cells are its paper table's, each the run the table shows") {
  Fixture f;
  store::Store s = store::Store::Open(f.db, true);
  const store::ReportReads reads(s);
  const std::string md = report::RenderValidationReport(reads, "validation3", "md", 0.02, kSweeps);
  CAPTURE(md);
  CHECK(md.find("## Validation of Table III (vertical jump, paper masses)\n") != std::string::npos);
  CHECK(md.find("| conventional | " + f.conv.substr(0, 12) + " (ok) | 0.1100 | 0.1111 |") !=
        std::string::npos);
  CHECK(md.find("stale (value changed since validation)") != std::string::npos);
  CHECK(md.find("| monoarticular k=10000 theta0=-90 | " + f.mono.substr(0, 12) +
                " (infeasible) | 0.2000 |") != std::string::npos);
  // The robust run is not the biarticular cell's: the cell has no run.
  CHECK(md.find("| biarticular k=10000 theta0=-90 | — | — |") != std::string::npos);
  CHECK(md.find(f.robust.substr(0, 12)) == std::string::npos);
  CHECK(md.find("1 of 3 cells validated; 3 flagged") != std::string::npos);

  const std::string csv = report::RenderValidationReport(reads, "validation3", "csv", 0.02, kSweeps);
  CHECK(csv.find("\nconventional," + f.conv.substr(0, 12) + " (ok),0.1100,0.1111,") !=
        std::string::npos);
  CHECK_THROWS_AS(report::RenderValidationReport(reads, "validation6", "md", 0.02, kSweeps),
                  std::invalid_argument);
  CHECK(report::ValidationTableNames() == std::vector<std::string>{"validation3", "validation4",
                                                                    "validation5", "validation7",
                                                                    "validation8"});
}

TEST_CASE("a validation table's cells and their order come from the table's sweep file") {
  Fixture f;
  store::Store s = store::Store::Open(f.db, true);
  const store::ReportReads reads(s);
  // The built-in layouts: Table IV row by row (angles), Table VII by mass set.
  const std::vector<report::CellSpec> t4 =
      report::TableCells("table4", report::LoadTableSweep(kSweeps, "table4"));
  REQUIRE(t4.size() == 15);
  CHECK((t4[0].angle_deg == -70 && t4[0].stiffness == 5000 && t4[1].stiffness == 10000 &&
         t4[3].angle_deg == -80));
  const std::string v7 = report::RenderValidationReport(reads, "validation7", "md", 0.02, kSweeps);
  CHECK(v7.find("| conventional masses I |") < v7.find("| biarticular k=10000 theta0=-90 masses I |"));
  CHECK(v7.find("| biarticular k=10000 theta0=-90 masses I |") < v7.find("| conventional masses II |"));
  const std::string v8 = report::RenderValidationReport(reads, "validation8", "md", 0.02, "");
  CHECK(v8.find("| conventional (broad) |") < v8.find("| biarticular k=5000 theta0=-80 |"));

  // Another sweeps folder: Table III without the monoarticular robot, Table
  // VII with mass sets V and II in that order.
  jumpsweep::testing::TempDir sweeps("validation_report_sweeps");
  std::ofstream(sweeps.File("table3.json")) << R"({"name": "table3", "cases": [{"robot": "conventional"},
    {"robot": "biarticular", "spring.stiffness": 10000, "spring.activation_angle_deg": -90}]})";
  std::ofstream(sweeps.File("table7.json")) << R"({"name": "table7", "grid": {"masses": ["V", "II"]},
    "cases": [{"robot": "conventional"}]})";
  const std::string dir = sweeps.path.string();
  const std::string v3 = report::RenderValidationReport(reads, "validation3", "md", 0.02, dir);
  CAPTURE(v3);
  CHECK(v3.find("monoarticular") == std::string::npos);
  CHECK(v3.find("1 of 2 cells validated") != std::string::npos);
  const std::string v7b = report::RenderValidationReport(reads, "validation7", "md", 0.02, dir);
  CHECK(v7b.find("| conventional masses V |") < v7b.find("| conventional masses II |"));
  CHECK(v7b.find("biarticular") == std::string::npos);
  CHECK(v7b.find("0 of 2 cells validated") != std::string::npos);
  CHECK_THROWS_AS(report::RenderValidationReport(reads, "validation8", "md", 0.02, dir), SpecError);
}
