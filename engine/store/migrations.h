// Schema migrations: schema/NNN_*.sql, embedded at build time (see
// targets.cmake), applied in order; the version is PRAGMA user_version.
#pragma once

#include <vector>

#include "engine/store/sqlite.h"

namespace jumpsweep::store {

struct Migration {
  int version;       // NNN of the file name; strictly increasing from 1
  const char* name;  // file name, e.g. "001_init.sql"
  const char* sql;   // its text
};

// All migrations this binary knows, in order (generated from schema/).
const std::vector<Migration>& Migrations();

// The newest schema version this binary knows.
int LatestSchemaVersion();

// PRAGMA user_version of `db` (0: empty or not a jumpsweep database).
int SchemaVersion(const Database& db);

// Throws DbError when `version` is newer than LatestSchemaVersion().
void CheckNotNewer(int version);

// Brings a writable database up to LatestSchemaVersion() (one transaction,
// so concurrent openers apply each migration once). Throws DbError for a
// database that is newer than this binary.
void Migrate(Database& db);

}  // namespace jumpsweep::store
