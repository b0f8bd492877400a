// Store: opening a database (checked, migrated when writable).
#include "engine/store/store.h"

#include <chrono>
#include <thread>

#include "engine/store/integrity.h"
#include "engine/store/migrations.h"

namespace jumpsweep::store {

namespace {

int64_t TableCount(const Database& db) {
  Statement tables(db, "SELECT count(*) FROM sqlite_master");
  tables.Step();
  return tables.ColumnInt64(0);
}

}  // namespace

Store Store::Open(const std::string& path, bool read_only) {
  Database db(path, read_only);
  if (!read_only) {
    // Refuse a file that is not ours before changing anything in it (the
    // switch to WAL rewrites its header).
    const int version = SchemaVersion(db);
    CheckNotNewer(version);
    if (version == 0) {
      if (TableCount(db) > 0) {
        throw DbInputError(path +
                           " is not a jumpsweep database (it holds tables, and schema "
                           "version 0); nothing was written");
      }
    }
    // A database from elsewhere is input: its pages must be sound and it
    // must carry no trigger or view of its own before anything is written.
    CheckIntegrity(db);
    CheckOwnTriggersAndViews(db, version);
    db.EnableWal();
    Migrate(db);
    return Store(std::move(db));
  }
  int version = SchemaVersion(db);
  const int latest = LatestSchemaVersion();
  // A file with no tables yet may be a database another process is
  // creating (its schema lands in one transaction, within milliseconds):
  // wait for it a little before calling it foreign.
  for (int i = 0; version == 0 && i < 40 && TableCount(db) == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    db = Database(path, /*read_only=*/true);  // a fresh look (an immutable open caches)
    version = SchemaVersion(db);
  }
  CheckNotNewer(version);
  if (version == 0) {
    throw DbInputError(path + " is not a jumpsweep database (schema version 0" +
                       (TableCount(db) == 0 ? ", no tables" : "") + ")");
  }
  if (version < latest) {
    throw DbInputError("database schema version " + std::to_string(version) +
                       " is older than this jumpsweep's (" + std::to_string(latest) +
                       "); open it once with a writing command (e.g. jumpsweep run) to upgrade it");
  }
  return Store(std::move(db));
}

}  // namespace jumpsweep::store
