#include "engine/store/integrity.h"

#include <map>
#include <mutex>
#include <utility>

#include "engine/store/migrations.h"
#include "engine/sweep/strict_json.h"

namespace jumpsweep::store {

namespace {

// (type, name) -> sql of the triggers and views in `db`.
using Objects = std::map<std::pair<std::string, std::string>, std::string>;

Objects TriggersAndViews(sqlite3* db) {
  Objects out;
  sqlite3_stmt* st = nullptr;
  Check(sqlite3_prepare_v2(db,
                           "SELECT type, name, coalesce(sql, '') FROM sqlite_master "
                           "WHERE type IN ('trigger', 'view')",
                           -1, &st, nullptr),
        db);
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    auto text = [&](int i) { return std::string(reinterpret_cast<const char*>(sqlite3_column_text(st, i))); };
    out[{text(0), text(1)}] = text(2);
  }
  sqlite3_finalize(st);
  Check(rc, db);
  return out;
}

// What the migrations up to `version` create: they run on an empty
// in-memory database, once per version per process.
const Objects& ExpectedObjects(int version) {
  static std::mutex mutex;
  static std::map<int, Objects> cache;
  std::lock_guard<std::mutex> lock(mutex);
  const auto it = cache.find(version);
  if (it != cache.end()) return it->second;
  sqlite3* mem = nullptr;
  Check(sqlite3_open(":memory:", &mem), mem);
  Objects objects;
  try {
    for (const Migration& m : Migrations()) {
      if (m.version > version) break;
      char* err = nullptr;
      const int rc = sqlite3_exec(mem, m.sql, nullptr, nullptr, &err);
      if (rc != SQLITE_OK) {
        const std::string msg = err ? err : sqlite3_errstr(rc);
        sqlite3_free(err);
        throw DbError(std::string("schema migration ") + m.name + " failed in memory: " + msg);
      }
    }
    objects = TriggersAndViews(mem);
  } catch (...) {
    sqlite3_close(mem);
    throw;
  }
  sqlite3_close(mem);
  return cache.emplace(version, std::move(objects)).first->second;
}

}  // namespace

void CheckIntegrity(const Database& db) {
  Statement st(db, "PRAGMA quick_check(1)");
  std::string finding = st.Step() ? st.ColumnText(0) : "no answer";
  if (finding == "ok") return;
  throw DbError(db.path() + " is corrupt: it fails SQLite's quick_check (nothing was written): " +
                    EchoKey(finding),
                SQLITE_CORRUPT);
}

void CheckOwnTriggersAndViews(const Database& db, int version) {
  const Objects found = TriggersAndViews(db.handle());
  const Objects& expected = ExpectedObjects(version);
  for (const auto& [id, sql] : found) {
    const auto it = expected.find(id);
    if (it != expected.end() && it->second == sql) continue;
    throw DbInputError(db.path() + " holds a " + id.first + " '" + EchoKey(id.second) + "' " +
                       (it == expected.end() ? "that jumpsweep does not create"
                                             : "whose definition is not jumpsweep's") +
                       " (it could rewrite what is written or read); nothing was written. Drop "
                       "it, or merge the runs into a new database");
  }
}

}  // namespace jumpsweep::store
