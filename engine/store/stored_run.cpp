// LoadStoredRun and the key lookups on a connection (stored_run.h).
#include "engine/store/stored_run.h"

#include "engine/spec/design.h"
#include "engine/store/stored_input.h"
#include "engine/sweep/strict_json.h"

namespace jumpsweep::store {

using nlohmann::json;

std::string ResolveKeyIn(const Database& db, const std::string& prefix) {
  if (prefix.empty()) throw QueryError("empty run key");
  Statement st(db, "SELECT key FROM runs WHERE substr(key, 1, ?) = ? ORDER BY key LIMIT 2");
  st.Bind(1, static_cast<int64_t>(prefix.size())).Bind(2, prefix);
  std::vector<std::string> found;
  while (st.Step()) found.push_back(st.ColumnText(0));
  if (found.empty()) throw QueryError("no run with key " + EchoKey(prefix) + " in " + db.path());
  if (found.size() > 1) {
    throw QueryError("run key prefix " + EchoKey(prefix) + " is ambiguous; give more digits");
  }
  return found[0];
}

std::vector<std::string> SweepKeysIn(const Database& db, const std::string& sweep) {
  Statement exists(db, "SELECT 1 FROM sweeps WHERE name = ?");
  exists.Bind(1, sweep);
  if (!exists.Step()) throw QueryError("no sweep named '" + EchoKey(sweep) + "' in " + db.path());
  std::vector<std::string> out;
  Statement st(db, "SELECT run_key FROM sweep_runs WHERE sweep_name = ? ORDER BY position, run_key");
  st.Bind(1, sweep);
  while (st.Step()) out.push_back(st.ColumnText(0));
  return out;
}

std::vector<std::string> AllRunKeys(const Database& db) {
  std::vector<std::string> out;
  Statement st(db, "SELECT key FROM runs ORDER BY key");
  while (st.Step()) out.push_back(st.ColumnText(0));
  return out;
}

std::optional<StoredRun> LoadStoredRun(const Database& db, const std::string& key, std::string* why,
                                       bool* corrupt) {
  if (corrupt) *corrupt = false;
  const auto damaged = [&](const std::string& what) {
    *why = "run " + key.substr(0, 12) + ": " + what + " (a damaged database)";
    if (corrupt) *corrupt = true;
    return std::nullopt;
  };
  if (!IsRunKey(key)) return damaged("the key is not 64 lowercase hex digits");
  Statement st(db,
                      "SELECT r.status, r.spec_json, s.free_points_json, s.performance_m "
                      "FROM runs AS r LEFT JOIN results AS s ON s.run_key = r.key WHERE r.key = ?");
  st.Bind(1, key);
  if (!st.Step()) {
    *why = "no run " + key;
    return std::nullopt;
  }
  StoredRun r;
  r.key = key;
  r.status = st.ColumnText(0);
  if (st.IsNull(2) || st.IsNull(3)) {
    *why = "run " + key.substr(0, 12) + " (" + r.status + ") has no stored motion";
    return std::nullopt;
  }
  // Everything below was written by the engine: anything else is damage,
  // reported for this run alone (validate --all goes on with the others).
  const json points = ParseStoredJsonOrDiscarded(st.ColumnText(2));
  if (points.is_array() && points.empty()) {
    *why = "run " + key.substr(0, 12) + " (" + r.status + ") has no stored motion";
    return std::nullopt;
  }
  if (!points.is_array()) return damaged("its free_points_json is not an array");
  for (const json& x : points) {
    if (!x.is_number()) return damaged("its free_points_json holds a non-number");
  }
  const json spec = ParseStoredJsonOrDiscarded(st.ColumnText(1));
  if (!spec.is_object()) return damaged("its spec_json is not a JSON object within the limits");
  try {
    r.spec = ResolveRunSpec(spec);
  } catch (const SpecError& e) {
    return damaged("its spec_json is not a valid run spec: " +
                   std::string(e.what()).substr(0, 200));
  }
  r.free_points = points.get<std::vector<double>>();
  r.performance_m = st.ColumnDouble(3);
  // A robust run's nominal value (schema 6 and later).
  Statement has(db, "SELECT 1 FROM pragma_table_info('results') WHERE name = 'nominal_performance_m'");
  if (has.Step()) {
    Statement nom(db, "SELECT nominal_performance_m FROM results WHERE run_key = ?");
    nom.Bind(1, key);
    if (nom.Step() && !nom.IsNull(0)) r.nominal_performance_m = nom.ColumnDouble(0);
  }
  if (r.free_points.size() != static_cast<size_t>(3 * r.spec.sim.layout.num_free)) {
    return damaged("its stored free points do not match its spline layout");
  }
  // A co-design run's winner belongs to its winning design (results.design_json,
  // schema 4 and later), not to the spec's nominal values: the run it is
  // validated as is the spec at those values.
  if (!r.spec.design.empty()) {
    json design;  // discarded when the column (schema 4) or the value is missing
    Statement col(db, "SELECT 1 FROM pragma_table_info('results') WHERE name = 'design_json'");
    if (col.Step()) {
      Statement d(db, "SELECT design_json FROM results WHERE run_key = ?");
      d.Bind(1, key);
      if (d.Step() && !d.IsNull(0)) design = ParseStoredJsonOrDiscarded(d.ColumnText(0));
    }
    const std::optional<RunSpec> designed = SpecAtStoredDesign(r.spec, design);
    if (!designed) return damaged("its design_json does not give a number for each of its design's coordinates");
    r.spec = *designed;
  }
  return r;
}

}  // namespace jumpsweep::store
