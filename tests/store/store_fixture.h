// Shared by the store's tests (tests/store/*_test.cpp): real run specs,
// a hand-made result, counts of rows, and a dump of every table, on
// database files in a temporary directory.
#pragma once

#include <functional>
#include <initializer_list>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "engine/result/run_result.h"
#include "engine/sim/timeseries.h"
#include "engine/spec/run_key_hash.h"
#include "engine/spec/run_spec.h"
#include "engine/store/run_queue.h"
#include "engine/store/store.h"
#include "tests/temp_dir.h"

namespace jumpsweep::store_test {

using namespace jumpsweep::store;

inline const double kNaN = std::numeric_limits<double>::quiet_NaN();

struct TempDir : jumpsweep::testing::TempDir {
  TempDir() : jumpsweep::testing::TempDir("store_test") {}
};

// (key, canonical spec) of a real RunSpec with stiffness k (N/m).
inline std::pair<std::string, std::string> Run(double k, const std::string& robot = "biarticular") {
  const RunSpec spec = ResolveRunSpec({{"spring.stiffness", k}, {"robot", robot}});
  return {RunKey(spec), CanonicalJson(spec).dump()};
}

inline RunList Runs(std::initializer_list<double> ks) {
  RunList out;
  for (double k : ks) out.push_back(Run(k));
  return out;
}

// A hand-made result: two starts, three sample rows (the last without step quantities).
inline RunResult MakeResult(const std::string& status, double height) {
  RunResult r;
  r.status = ParseRunStatus(status).value();
  r.error = status == "ok" ? "" : "trunk angle 12 deg > 10 deg";
  r.best_start = 1;
  r.summary.jump_height_m = height;
  r.summary.performance = height;
  r.summary.takeoff_time_s = 0.21;
  r.summary.peak_torque_Nm = {19.5, 18.25, 7.0};
  r.summary.peak_velocity_radps = {12.0, 15.5, 9.0};
  r.summary.spring_engaged = true;
  r.summary.engage_time_s = 0.05;
  r.summary.rest_length_m = 0.31;
  r.summary.feasibility.violations = {"one", "two"};
  r.objective = 0.125;
  r.free_points = {0.1, 0.2, 0.3};
  for (int i = 0; i < 2; ++i) {
    StartResult s;
    s.index = i;
    s.guess = i ? "perturbed:linear" : "linear";
    s.status = ParseRunStatus(status).value();
    s.final_cost = 0.1 * (i + 1);
    s.jump_height_m = height;
    s.feasible = status == "ok";
    s.iterations = 10 + i;
    s.termination = "CONVERGENCE";
    s.free_points = {1, 2, 3};
    r.starts.push_back(s);
  }
  const size_t width = TimeSeriesColumns().size();
  for (int k = 0; k < 3; ++k) {
    std::vector<double> row(width);
    for (size_t c = 0; c < width; ++c) row[c] = k * 100.0 + c + height;
    if (k == 2) row[13] = row[14] = kNaN;  // tau: no step after t_f
    r.samples.push_back(row);
  }
  r.wall_time_s = 1.5;
  return r;
}

inline int64_t Count(Store& s, const std::string& sql, const std::vector<Value>& params = {}) {
  return std::get<int64_t>(Select(s.db(), sql, params).rows.at(0).at(0));
}

inline int64_t RowsOf(Store& s, const std::string& table, const std::string& key) {
  return Count(s, "SELECT count(*) FROM " + table + " WHERE run_key = ?", {key});
}

// Every row of every table, as text, for "unchanged" checks.
inline std::string Dump(const std::string& path) {
  Store s = Store::Open(path, true);
  std::string out;
  for (const char* t : {"sweeps", "sweep_runs", "runs", "results", "starts", "samples"}) {
    Table tab = Select(s.db(), std::string("SELECT * FROM ") + t + " ORDER BY 1, 2");
    out += std::string("#") + t + "\n";
    for (const auto& row : tab.rows) {
      for (const Value& v : row) out += ValueToString(v) + "|";
      out += "\n";
    }
  }
  return out;
}

inline void SetUserVersion(const std::string& path, int v) {
  Database db(path, false);
  db.Exec("PRAGMA user_version = " + std::to_string(v));
}

inline std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

inline std::vector<std::string> Names(const Table& t, size_t col = 0) {
  std::vector<std::string> out;
  for (const auto& row : t.rows) out.push_back(ValueToString(row.at(col)));
  return out;
}

// Registers a sweep in the database at `path` through a Store of its own.
inline void RegisterIn(const std::string& path, const std::string& name, const std::string& title,
                       const std::string& sweep_path, const RunList& runs) {
  Store s = Store::Open(path);
  RunQueue(s).RegisterSweep(name, title, sweep_path, runs);
}

}  // namespace jumpsweep::store_test
