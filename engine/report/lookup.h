// Finding a paper table's cells among the runs in the database.
//
// Cells are found by their spec values (task, robot, masses, stiffness,
// activation angle), not by sweep name or run key, so any database holding
// the runs works whatever their search settings. A cell whose run is absent,
// pending or running is `missing`; one whose run failed or is infeasible is
// `failed` / `infeasible`; those cells never show an engine number. An ok
// cell whose run the torque-limited MuJoCo replay judged not performed
// (`jumpsweep validate`, docs/validation.md) shows its number marked
// `(not performed)`.
#pragma once

#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "engine/report/cell.h"
#include "engine/result/status.h"
#include "engine/store/report_reads.h"

namespace jumpsweep::report {

// Not compared (a conventional robot's spring keys).
inline constexpr double kAny = std::numeric_limits<double>::quiet_NaN();

// The spec values that identify one cell of a paper table.
struct CellSpec {
  std::string task, robot, masses;               // masses: a set name
  double stiffness = kAny, angle_deg = kAny;     // N/m, deg; kAny for conventional
};

// The cell of a run's canonical spec JSON (CanonicalJson): its task, robot
// and mass set, and its spring unless the robot is conventional.
CellSpec CellSpecOf(const nlohmann::json& canonical);

// One run in the database with the result columns the tables use.
struct RunRow {
  std::string key, engine_version;
  RunStatus status = RunStatus::kPending;
  nlohmann::json spec;
  std::optional<double> wall_time_s, height_m, distance_m;
  std::optional<double> performance_m;  // the task's J_perf (height or distance), m
  double finished_at = 0;
  // The winner's flights, lowest body point and spring.
  std::optional<double> jumps, unweightings, min_clearance_m, peak_tension_N;
  std::string min_clearance_point, best_origin;
  // The torque-limited replay's verdict on the stored result (nullopt: not
  // judged, or judged before the value last changed), and why not.
  std::optional<bool> performed;
  std::string verdict;
};

// Every run with a readable spec, with its result if any.
std::vector<RunRow> LoadRuns(const store::ReportReads& reads);

// The run of `cell` among `runs`: of those whose spec has the cell's values
// (co-design and robust runs have no fixed cell), the best status (ok, then
// infeasible, then failed, then pending or running), then the latest
// finished; nullptr when none matches. The paper tables' cells and the
// validation tables' are the runs it finds.
const RunRow* FindCellRun(const std::vector<RunRow>& runs, const CellSpec& cell);

enum class Metric { kHeight, kDistance };

// The engine's outcome for one cell: a number only when the run is ok.
struct Outcome {
  // The jump height or distance in m (Entry::Metres, marked not performed
  // when the torque-limited replay does not perform it), or missing,
  // infeasible, failed.
  Entry value = Entry::Without(Entry::Kind::kMissing);
  double wall_time_s = 0;
  std::string key;  // the run found ("" when none matched)
  bool ok() const { return value.kind == Entry::Kind::kNumber; }
};

// Looks cells up and collects the runs a table used, for its notes.
class Lookup {
 public:
  explicit Lookup(const std::vector<RunRow>& runs) : runs_(runs) {}

  // The run for a cell (the best status among matching runs, then the
  // latest) and its value.
  Outcome Get(const CellSpec& cell, Metric metric);

  // The notes on the runs used so far: what a value is, the runs' settings
  // and engine versions, the physical-jump rules over the ok cells, the
  // winners' origin and spring, and the cell counts.
  std::vector<std::string> SettingsNotes(const std::string& engine_version) const;

 private:
  const std::vector<RunRow>& runs_;
  std::set<const RunRow*> used_;
  std::map<std::string, int> counts_;
};

}  // namespace jumpsweep::report
