#include "engine/report/lookup.h"
#include "engine/store/stored_input.h"

#include <algorithm>
#include <cmath>

#include "engine/report/format.h"
#include "engine/result/start_origin.h"
#include "engine/result/status.h"

namespace jumpsweep::report {
namespace {

using nlohmann::json;


bool NumberMatches(const json& spec, const char* key, double want) {
  if (std::isnan(want)) return true;
  const auto it = spec.find(key);
  return it != spec.end() && it->is_number() && std::fabs(it->get<double>() - want) < 1e-9;
}

bool TextMatches(const json& spec, const char* key, const std::string& want) {
  const auto it = spec.find(key);
  return it != spec.end() && it->is_string() && it->get<std::string>() == want;
}

int StatusRank(RunStatus status) {
  switch (status) {
    case RunStatus::kOk: return 0;
    case RunStatus::kInfeasible: return 1;
    case RunStatus::kFailed: return 2;
    default: return 3;  // running, pending
  }
}

// What a cell's number means (the README's "A run's value").
const char* const kValueDefinition =
    "Value: each cell is the best task performance among the motions its search found that are "
    "feasible on the step ladder h, h/2, ..., h/64 (at every step, and the value spread by at most "
    "1 % over the ladder): |tau| <= 1.01 x 20 N m at every step and |qdot| <= 1.01 x 20 rad/s on "
    "the continuous spline, trunk within 10 deg of upright at t_f, penetration <= 2 mm, exactly "
    "one jump (a flight of >= 20 ms entered with upward COM velocity; lift-offs entered moving "
    "down are unweighting), every body point other than heel and toe at or above the ground, "
    "and no impact (heel and toe approach the ground at <= 0.1 mm/s). Penalty and regularizing terms "
    "steer the search only; they never rank two feasible motions. A sweep's cells are "
    "cross-seeded: every cell also tried every other cell's winner (the motion does not depend "
    "on the spring).";

// A spec value as text ("?" if absent).
std::string SpecText(const json& spec, const char* key) {
  const auto it = spec.find(key);
  if (it == spec.end()) return "?";
  return it->is_number_float() ? Short(it->get<double>()) : it->dump();
}

std::string Join(const std::set<std::string>& s) {
  std::string out;
  for (const auto& x : s) out += (out.empty() ? "" : " | ") + x;
  return out;
}

}  // namespace

const RunRow* FindCellRun(const std::vector<RunRow>& runs, const CellSpec& w) {
  const RunRow* best = nullptr;
  for (const RunRow& r : runs) {
    if (!TextMatches(r.spec, "task", w.task) || !TextMatches(r.spec, "robot", w.robot) ||
        !TextMatches(r.spec, "masses", w.masses) ||
        !NumberMatches(r.spec, "spring.stiffness", w.stiffness) ||
        !NumberMatches(r.spec, "spring.activation_angle_deg", w.angle_deg) ||
        r.spec.contains("design") || r.spec.contains("robust")) {  // co-design, robust: no fixed cell
      continue;
    }
    if (!best || StatusRank(r.status) < StatusRank(best->status) ||
        (StatusRank(r.status) == StatusRank(best->status) && r.finished_at > best->finished_at)) {
      best = &r;
    }
  }
  return best;
}

CellSpec CellSpecOf(const json& canonical) {
  CellSpec c;
  c.task = canonical.at("task").get<std::string>();
  c.robot = canonical.at("robot").get<std::string>();
  const json& masses = canonical.at("masses");
  c.masses = masses.is_string() ? masses.get<std::string>() : masses.dump();
  if (c.robot != "conventional") {
    c.stiffness = canonical.at("spring.stiffness").get<double>();
    c.angle_deg = canonical.at("spring.activation_angle_deg").get<double>();
  }
  return c;
}

std::vector<RunRow> LoadRuns(const store::ReportReads& reads) {
  const store::Table t = reads.RunsWithResults();
  std::vector<RunRow> runs;
  for (const auto& row : t.rows) {
    RunRow r;
    r.key = store::ValueToString(row[0]);
    r.status = store::StatusOf(store::ValueToString(row[1]));
    r.spec = store::ParseStoredJsonOrDiscarded(store::ValueToString(row[2]));
    if (!r.spec.is_object()) continue;
    r.engine_version = store::ValueToString(row[3]);
    r.wall_time_s = store::ValueToDouble(row[4]);
    r.finished_at = store::ValueToDouble(row[5]).value_or(0);
    r.height_m = store::ValueToDouble(row[6]);
    r.distance_m = store::ValueToDouble(row[7]);
    r.performance_m = store::ValueToDouble(row[17]);
    r.jumps = store::ValueToDouble(row[8]);
    r.unweightings = store::ValueToDouble(row[9]);
    r.min_clearance_m = store::ValueToDouble(row[10]);
    r.min_clearance_point = store::ValueToString(row[11]);
    r.peak_tension_N = store::ValueToDouble(row[12]);
    r.best_origin = store::ValueToString(row[13]);
    // A verdict on the value still stored (cross-seeding may have improved it since).
    const auto source = store::ValueToDouble(row[16]), value = store::ValueToDouble(row[17]);
    if (const auto p = store::ValueToDouble(row[14]); p && source && value && std::fabs(*source - *value) <= 1e-12) {
      r.performed = *p != 0;
      r.verdict = store::ValueToString(row[15]);
    }
    runs.push_back(std::move(r));
  }
  return runs;
}

Outcome Lookup::Get(const CellSpec& cell, Metric metric) {
  const RunRow* r = FindCellRun(runs_, cell);
  Outcome o;
  if (r) {
    used_.insert(r);
    o.key = r->key;
  }
  if (r && r->status == RunStatus::kOk) {
    if (const auto& v = metric == Metric::kHeight ? r->height_m : r->distance_m) {
      o.value = Entry::Metres(*v, r->performed && !*r->performed);
      o.wall_time_s = r->wall_time_s.value_or(0);
    }
  } else if (r) {
    o.value = Entry::Without(r->status);
  }
  counts_[KindName(o.value.kind)]++;
  return o;
}

std::vector<std::string> Lookup::SettingsNotes(const std::string& engine_version) const {
  std::set<std::string> settings, versions;
  for (const RunRow* r : used_) {
    settings.insert("search.evaluations " + SpecText(r->spec, "search.evaluations") +
                    ", search.polish " + SpecText(r->spec, "search.polish") + ", starts " +
                    SpecText(r->spec, "starts") + ", solver.max_iterations " +
                    SpecText(r->spec, "solver.max_iterations") + ", solver.function_tolerance " +
                    SpecText(r->spec, "solver.function_tolerance"));
    if (!r->engine_version.empty()) versions.insert(r->engine_version);
  }
  std::vector<std::string> notes;
  notes.push_back(kValueDefinition);
  notes.push_back("Settings: " + (settings.empty() ? std::string("no runs found") : Join(settings)));
  notes.push_back("Engine version of the runs: " +
                  (versions.empty() ? std::string("none finished") : Join(versions)) +
                  "; report by " + engine_version);
  // The physical-jump rules over the ok cells used.
  int ok = 0, one_jump = 0, unweighting = 0, cross = 0;
  double lowest = INFINITY, tension = 0;  // m, N
  std::string lowest_point;
  for (const RunRow* r : used_) {
    if (r->status != RunStatus::kOk) continue;
    ++ok;
    one_jump += r->jumps.value_or(-1) == 1;
    unweighting += r->unweightings.value_or(0) > 0;
    cross += ParseStartOrigin(r->best_origin) == StartOrigin::kCrossSeed;
    tension = std::max(tension, r->peak_tension_N.value_or(0));
    if (r->min_clearance_m && *r->min_clearance_m < lowest) {
      lowest = *r->min_clearance_m;
      lowest_point = r->min_clearance_point;
    }
  }
  if (ok > 0) {
    notes.push_back("Physical jump: " + std::to_string(one_jump) + " of " + std::to_string(ok) +
                    " ok cells jump exactly once (" + std::to_string(unweighting) +
                    " after an unweighting lift-off); lowest body point over the cells " +
                    Fixed(lowest * 1000, 1) + " mm (" + lowest_point + ")");
    notes.push_back("Winners: " + std::to_string(cross) + " of " + std::to_string(ok) +
                    " cells hold a motion found by cross-seeding (another cell's winner, "
                    "replayed and polished); largest peak spring tension " + Fixed(tension, 1) +
                    " N");
  }
  // The torque-limited MuJoCo replays' verdicts over the ok cells used, and
  // which of the verdict's rules the cells marked (not performed) miss.
  int judged = 0, not_performed = 0;
  std::map<std::string, int> missed;
  for (const RunRow* r : used_) {
    if (r->status != RunStatus::kOk || !r->performed) continue;
    ++judged;
    if (*r->performed) continue;
    ++not_performed;
    std::set<std::string> rules;
    for (size_t at = 0; at <= r->verdict.size();) {
      const size_t end = std::min(r->verdict.find("; ", at), r->verdict.size());
      const std::string why = r->verdict.substr(at, end - at);
      rules.insert(why.find("tracking error") != std::string::npos ? "tracking error"
                   : why.rfind("trunk", 0) == 0                       ? "upright at t_f"
                   : why.rfind("the replay failed", 0) == 0           ? "replay failed"
                                                                      : "value");
      at = end + 2;
    }
    for (const auto& rule : rules) ++missed[rule];
  }
  if (judged > 0) {
    std::string miss;
    for (const auto& [rule, n] : missed) miss += (miss.empty() ? "" : ", ") + rule + " " + std::to_string(n);
    notes.push_back("Torque-limited robot (MuJoCo replay of jumpsweep validate): " +
                    std::to_string(judged - not_performed) + " of " + std::to_string(judged) +
                    " judged cells performed" +
                    (not_performed ? "; the cells marked (not performed) miss: " + miss : ""));
  }
  std::string cells = "Cells:";
  for (const char* s : {StatusName(RunStatus::kOk), StatusName(RunStatus::kInfeasible),
                        StatusName(RunStatus::kFailed), KindName(Entry::Kind::kMissing)}) {
    const auto it = counts_.find(s);
    cells += std::string(" ") + s + " " + std::to_string(it == counts_.end() ? 0 : it->second);
  }
  notes.push_back(cells);
  return notes;
}

}  // namespace jumpsweep::report
