// Merge: shard databases into one (merge.h). Inputs are read through their own
// read-only connections rather than ATTACH: SQLite refuses ATTACH inside a
// transaction and allows at most 10 attached databases, while the merge
// must be one transaction over any number of shards.
#include "engine/store/merge.h"

#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>

#include "engine/result/start_origin.h"
#include "engine/store/integrity.h"
#include "engine/store/migrations.h"
#include "engine/store/store.h"
#include "engine/store/stored_input.h"
#include "engine/sweep/strict_json.h"

namespace jumpsweep::store {

namespace {

// Exact, NULL-safe equality of two cells (SQL `IS`, plus equal types).
bool Identical(sqlite3_value* a, sqlite3_value* b) {
  const int ta = sqlite3_value_type(a);
  if (ta != sqlite3_value_type(b)) return false;
  switch (ta) {
    case SQLITE_NULL:
      return true;
    case SQLITE_INTEGER:
      return sqlite3_value_int64(a) == sqlite3_value_int64(b);
    case SQLITE_FLOAT:
      return sqlite3_value_double(a) == sqlite3_value_double(b);
    default: {
      const void* pa = sqlite3_value_blob(a);
      const void* pb = sqlite3_value_blob(b);
      const int na = sqlite3_value_bytes(a), nb = sqlite3_value_bytes(b);
      return na == nb && (na == 0 || std::memcmp(pa, pb, na) == 0);
    }
  }
}

bool Finished(std::optional<RunStatus> status) {
  return status && IsFinished(*status);
}

// Copies one table's rows of a run from an input into OUT (after deleting
// OUT's), keeping every value's type.
class RowCopier {
 public:
  RowCopier(const Database& in, Database& out, const std::string& table, const std::string& in_path)
      : in_path_(in_path),
        table_(table),
        cols_(ColumnsOf(out, table)),
        select_(in, "SELECT " + ColumnList(cols_) + " FROM " + table + " WHERE run_key = ?"),
        count_(out, "SELECT count(*) FROM " + table + " WHERE run_key = ?"),
        delete_(out, "DELETE FROM " + table + " WHERE run_key = ?"),
        insert_(out, "INSERT INTO " + table + " (" + ColumnList(cols_) + ") VALUES (" +
                         Placeholders(cols_.size()) + ")") {}

  // Copies only when OUT holds no row of the run.
  void CopyIfAbsent(const std::string& key) {
    count_.Reset();
    count_.Bind(1, key);
    count_.Step();
    if (count_.ColumnInt64(0) == 0) Copy(key);
  }

  void Copy(const std::string& key) {
    delete_.Reset();
    delete_.Bind(1, key).Run();
    select_.Reset();
    select_.Bind(1, key);
    while (select_.Step()) {
      insert_.Reset();
      for (size_t c = 0; c < cols_.size(); ++c) {
        CheckJsonCell(key, c);
        insert_.BindValue(static_cast<int>(c) + 1, select_.RawColumn(static_cast<int>(c)));
      }
      insert_.Run();
    }
  }

 private:
  // A *_json column holds strict JSON within the readers' limits (a value
  // nested 100,000 deep would crash whoever dumps it later).
  void CheckJsonCell(const std::string& key, size_t c) {
    const std::string& col = cols_[c];
    if (col.size() < 5 || col.compare(col.size() - 5, 5, "_json") != 0) return;
    if (select_.IsNull(static_cast<int>(c))) return;
    if (ParseStoredJsonOrDiscarded(select_.ColumnText(static_cast<int>(c))).is_discarded()) {
      throw DbInputError("cannot merge " + in_path_ + ": run " + key + ": " + table_ + "." + col +
                         " is not valid JSON within the limits (64 levels, 16 MiB); nothing "
                         "was written");
    }
  }

  std::string in_path_, table_;
  std::vector<std::string> cols_;
  Statement select_, count_, delete_, insert_;
};

// Merges one input into OUT (inside the caller's transaction).
class InputMerger {
 public:
  InputMerger(const Database& in, const std::string& in_path, Database& out)
      : in_(in),
        in_path_(in_path),
        out_(out),
        run_cols_(ColumnsOf(out, "runs")),
        result_cols_(ColumnsOf(out, "results")),
        own_cols_(OwnSearchColumns(out)),
        out_status_(out, "SELECT status FROM runs WHERE key = ?"),
        upsert_run_(out, UpsertRunSql()),
        insert_pending_(out,
                        "INSERT INTO runs (key, spec_json, attempts) VALUES (?, ?, ?) "
                        "ON CONFLICT (key) DO NOTHING"),
        in_result_(in, "SELECT " + ColumnList(result_cols_) + " FROM results WHERE run_key = ?"),
        out_result_(out, "SELECT " + ColumnList(result_cols_) + " FROM results WHERE run_key = ?"),
        results_(in, out, "results", in_path),
        starts_(in, out, "starts", in_path),
        samples_(in, out, "samples", in_path),
        cross_seed_(in, out, "cross_seed", in_path),
        validation_(in, out, "validation", in_path) {}

  void Merge(MergeReport* report, std::vector<std::string>* conflicts) {
    MergeSweeps(report);
    Statement runs(in_, "SELECT " + ColumnList(run_cols_) + " FROM runs ORDER BY key");
    while (runs.Step()) MergeRun(runs, report, conflicts);
    report->memberships_added += AddMissing("sweep_runs", "sweep_name, run_key, position", 3,
                                            "sweep_name, run_key");
  }

 private:
  std::string UpsertRunSql() const {
    std::string sql = "INSERT INTO runs (" + ColumnList(run_cols_) + ") VALUES (" +
                      Placeholders(run_cols_.size()) + ") ON CONFLICT (key) DO UPDATE SET ";
    for (size_t i = 0; i < run_cols_.size(); ++i) {
      sql += (i ? ", \"" : "\"") + run_cols_[i] + "\" = excluded.\"" + run_cols_[i] + "\"";
    }
    return sql;
  }

  // Copies the input's rows of `table` (its `columns`, `count` of them)
  // that the output lacks (by the unique `conflict` columns); returns how
  // many were added.
  int64_t AddMissing(const std::string& table, const std::string& columns, int count,
                     const std::string& conflict) {
    Statement rows(in_, "SELECT " + columns + " FROM " + table);
    Statement insert(out_, "INSERT INTO " + table + " (" + columns + ") VALUES (" + Placeholders(count) +
                               ") ON CONFLICT (" + conflict + ") DO NOTHING");
    int64_t added = 0;
    while (rows.Step()) {
      insert.Reset();
      for (int c = 0; c < count; ++c) insert.BindValue(c + 1, rows.RawColumn(c));
      insert.Run();
      added += out_.Changes();
    }
    return added;
  }

  void MergeSweeps(MergeReport* report) {
    report->sweeps_added += AddMissing("sweeps", "name, title, path, created_at", 4, "name");
  }

  // `row` is an input runs row in run_cols_ order (key first).
  void MergeRun(Statement& row, MergeReport* report, std::vector<std::string>* conflicts) {
    const std::string key = CheckedInputKey(row);
    const RunStatus status = StatusOf(row.ColumnText(Index("status")));
    out_status_.Reset();
    out_status_.Bind(1, key);
    const bool in_out = out_status_.Step();
    const std::optional<RunStatus> out_status =
        in_out ? std::optional<RunStatus>(StatusOf(out_status_.ColumnText(0))) : std::nullopt;
    if (!Finished(status)) {  // interrupted or never started there: pending here
      if (!in_out) {
        insert_pending_.Reset();
        insert_pending_.BindValue(1, row.RawColumn(0))
            .BindValue(2, row.RawColumn(Index("spec_json")))
            .BindValue(3, row.RawColumn(Index("attempts")))
            .Run();
        ++report->runs_pending;
      }
      return;
    }
    if (Finished(out_status)) {
      if (status == RunStatus::kFailed) {  // OUT has a result or a failure already: keep it
        ++report->runs_unchanged;
        return;
      }
      if (out_status != RunStatus::kFailed) {
        // Both have results. The run's own search (its pass-0 starts) is a
        // function of its spec and must agree; cross-seeding may since have
        // improved either copy, and the better value is kept.
        if (!SameOwnSearch(key)) {
          conflicts->push_back(key);
          return;
        }
        if (out_status == status && SameResults(key)) {
          validation_.CopyIfAbsent(key);  // the same result: its validation holds for OUT's too
          ++report->runs_unchanged;
          return;
        }
        if (!(InputIsBetter(key))) {
          ++report->runs_unchanged;
          return;
        }
        // The input's copy was improved further: take it.
      }
      // OUT failed, the input has a result: take it.
    }
    upsert_run_.Reset();
    for (size_t c = 0; c < run_cols_.size(); ++c) {
      upsert_run_.BindValue(static_cast<int>(c) + 1, row.RawColumn(static_cast<int>(c)));
    }
    upsert_run_.Run();
    results_.Copy(key);
    starts_.Copy(key);
    samples_.Copy(key);
    cross_seed_.Copy(key);
    validation_.Copy(key);  // a validation belongs to the result it re-simulated
    ++report->runs_copied;
  }

  // The row's key, checked: 64 lowercase hex digits, the hash of the row's
  // spec text (under this or an earlier model version), and that spec
  // strict JSON within the limits. A key that is not its spec's hash would
  // let a shard put any result under any run (and a crafted key could name
  // a path or carry markup).
  std::string CheckedInputKey(Statement& row) {
    const std::string key = row.ColumnText(0);
    const std::string where = "cannot merge " + in_path_ + ": run '" + EchoKey(key) + "'";
    if (!IsRunKey(key)) {
      throw DbInputError(where + ": the key is not " + std::to_string(kRunKeyLength) +
                         " lowercase hex digits (a damaged or crafted database); nothing was "
                         "written");
    }
    const std::string spec = row.ColumnText(Index("spec_json"));
    if (!ParseStoredJsonOrDiscarded(spec).is_object()) {
      throw DbInputError(where + ": its spec_json is not a JSON object within the limits (64 "
                         "levels, 16 MiB); nothing was written");
    }
    if (!KeyMatchesSpec(key, spec)) {
      throw DbInputError(where + ": the key is not the hash of the run's spec (a damaged or "
                         "crafted database); nothing was written");
    }
    return key;
  }

  // The pass-0 starts rows of the run's own search (not the replays of stored
  // motions, which depend on what its database held), all columns but the
  // wall time, in index order.
  bool SameOwnSearch(const std::string& key) {
    const std::string sql = "SELECT " + ColumnList(own_cols_) + " FROM starts WHERE run_key = ? AND pass = 0 "
        "AND origin <> '" + std::string(OriginName(StartOrigin::kStored)) + "' ORDER BY idx";
    Statement a(in_, sql), b(out_, sql);
    a.Bind(1, key);
    b.Bind(1, key);
    for (;;) {
      const bool ra = a.Step(), rb = b.Step();
      if (ra != rb) return false;
      if (!ra) return true;
      for (size_t c = 0; c < own_cols_.size(); ++c) {
        if (!Identical(a.RawColumn(static_cast<int>(c)), b.RawColumn(static_cast<int>(c)))) return false;
      }
    }
  }

  // The input's value beats OUT's (an ok run beats an infeasible one).
  bool InputIsBetter(const std::string& key) {
    const std::string sql =
        "SELECT CASE WHEN r.status = 'ok' THEN s.performance_m END FROM runs AS r "
        "LEFT JOIN results AS s ON s.run_key = r.key WHERE r.key = ?";
    Statement a(in_, sql), b(out_, sql);
    a.Bind(1, key);
    b.Bind(1, key);
    a.Step();
    b.Step();
    if (a.IsNull(0)) return false;
    return b.IsNull(0) || a.ColumnDouble(0) > b.ColumnDouble(0);
  }

  bool SameResults(const std::string& key) {
    in_result_.Reset();
    out_result_.Reset();
    in_result_.Bind(1, key);
    out_result_.Bind(1, key);
    const bool a = in_result_.Step(), b = out_result_.Step();
    if (a != b) return false;
    if (!a) return true;
    for (size_t c = 0; c < result_cols_.size(); ++c) {
      if (!Identical(in_result_.RawColumn(static_cast<int>(c)),
                     out_result_.RawColumn(static_cast<int>(c)))) {
        return false;
      }
    }
    return true;
  }

  int Index(const std::string& col) const {
    for (size_t i = 0; i < run_cols_.size(); ++i) {
      if (run_cols_[i] == col) return static_cast<int>(i);
    }
    throw DbError("runs has no column " + col);
  }

  const Database& in_;
  const std::string in_path_;
  Database& out_;
  static std::vector<std::string> OwnSearchColumns(const Database& db) {
    std::vector<std::string> cols;
    for (const std::string& c : ColumnsOf(db, "starts")) {
      if (c != "wall_time_s") cols.push_back(c);
    }
    return cols;
  }

  std::vector<std::string> run_cols_, result_cols_, own_cols_;
  Statement out_status_, upsert_run_, insert_pending_, in_result_, out_result_;
  RowCopier results_, starts_, samples_, cross_seed_, validation_;
};

}  // namespace

MergeReport Merge(const std::string& out_path, const std::vector<std::string>& in_paths) {
  const int ours = LatestSchemaVersion();
  std::error_code ec;
  // A dangling link would have SQLite create its target, which a refused
  // merge could not tell from a file of its own to remove.
  if (std::filesystem::is_symlink(out_path, ec) && !std::filesystem::exists(out_path, ec)) {
    throw DbInputError("cannot merge into " + out_path +
                       ": it is a symbolic link to a missing file (give the target itself); "
                       "nothing was written");
  }
  std::vector<Database> inputs;
  for (const std::string& p : in_paths) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) {
      throw DbInputError("cannot merge " + p + ": " +
                         (std::filesystem::exists(p, ec) ? "not a regular file" : "no such file") +
                         " (nothing was written)");
    }
    Database in(p, /*read_only=*/true);
    const int v = SchemaVersion(in);
    if (v != ours) {
      throw DbInputError("cannot merge " + p + ": its schema version is " + std::to_string(v) +
                         ", this jumpsweep's is " + std::to_string(ours) +
                         " (merge databases of the same schema version; nothing was written)");
    }
    CheckIntegrity(in);  // a damaged shard is refused before anything is written
    inputs.push_back(std::move(in));
  }
  // After the inputs: a bad input leaves no new OUT behind. A refused or
  // failed merge removes an OUT it created.
  const bool out_existed = std::filesystem::exists(out_path, ec);
  std::optional<Store> out_store;
  auto remove_new_out = [&] {
    if (out_existed) return;
    out_store.reset();
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
      std::filesystem::remove(out_path + suffix, ec);
    }
  };
  try {
    out_store.emplace(Store::Open(out_path));
  } catch (...) {
    remove_new_out();
    throw;
  }
  Store& out = *out_store;
  MergeReport report;
  std::vector<std::string> conflicts;
  std::vector<std::string> conflict_sources;
  std::optional<Transaction> tx;
  try {
    tx.emplace(out.db());
    for (size_t i = 0; i < inputs.size(); ++i) {
      InputMerger(inputs[i], in_paths[i], out.db()).Merge(&report, &conflicts);
      conflict_sources.resize(conflicts.size(), in_paths[i]);
    }
  } catch (...) {  // a crafted row, a constraint, a full disk: nothing stays
    tx.reset();    // rolls back
    remove_new_out();
    throw;
  }
  if (!conflicts.empty()) {
    std::string msg = std::to_string(conflicts.size()) +
                      " run(s) have a different own search in " + out_path +
                      " and an input; nothing was written:";
    for (size_t i = 0; i < conflicts.size(); ++i) {
      msg += "\n  " + conflicts[i] + " (" + conflict_sources[i] + ")";
    }
    tx.reset();  // rolls back
    remove_new_out();
    throw MergeConflictError(msg, conflicts);
  }
  try {
    tx->Commit();
  } catch (...) {
    tx.reset();
    remove_new_out();
    throw;
  }
  return report;
}

}  // namespace jumpsweep::store
