#include "engine/store/migrations.h"

#include <string>

namespace jumpsweep::store {

int LatestSchemaVersion() {
  // Numbers increase strictly. A number may be skipped (work developed in
  // parallel reserves its migration's number; the gap closes when it lands),
  // but never repeated or out of order.
  const auto& m = Migrations();
  int last = 0;
  for (const Migration& x : m) {
    if (x.version <= last) {
      throw DbError(std::string("schema migrations are not numbered in increasing order: ") + x.name);
    }
    last = x.version;
  }
  return last;
}

int SchemaVersion(const Database& db) {
  Statement st(db, "PRAGMA user_version");
  st.Step();
  return static_cast<int>(st.ColumnInt64(0));
}

void CheckNotNewer(int version) {
  const int latest = LatestSchemaVersion();
  if (version > latest) {
    throw DbInputError("database schema version " + std::to_string(version) +
                       " is newer than this jumpsweep (knows up to " + std::to_string(latest) +
                       "); upgrade jumpsweep");
  }
}

void Migrate(Database& db) {
  const int latest = LatestSchemaVersion();
  CheckNotNewer(SchemaVersion(db));
  if (SchemaVersion(db) == latest) return;
  Transaction tx(db);
  const int current = SchemaVersion(db);  // re-read under the write lock
  CheckNotNewer(current);
  for (const Migration& m : Migrations()) {
    if (m.version <= current) continue;
    try {
      db.Exec(m.sql);
    } catch (const DbError& e) {
      throw DbError(std::string("schema migration ") + m.name + " failed: " + e.what(), e.code());
    }
    db.Exec("PRAGMA user_version = " + std::to_string(m.version));
  }
  tx.Commit();
}

}  // namespace jumpsweep::store
