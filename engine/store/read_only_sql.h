// `jumpsweep sql`: one read-only statement on a database file, within
// limits of time, rows and memory.
#pragma once

#include <cstdint>
#include <string>

#include "engine/store/sqlite.h"

namespace jumpsweep::store {

// What `jumpsweep sql` may use. A statement that reaches a limit is
// stopped and refused (QueryError), its result not shown.
struct SqlLimits {
  double timeout_s = 60;                   // its wall time, s
  int64_t max_rows = 1000000;              // rows of the result
  int64_t max_bytes = int64_t{256} << 20;  // the result in memory, and any one value, bytes;
                                           // SQLite's heap (sorting, temporary tables) gets
                                           // 64 MiB more
};

// Runs one read-only statement on a read-only connection to `path`. An
// authorizer allows only SELECT, reads, functions, recursive CTEs and
// introspection pragmas (table_info, index_list, ..., user_version read).
// Within `limits`. Throws QueryError for refused or malformed SQL and for
// a limit reached, DbInputError for a newer schema or a file that is not
// a jumpsweep database, DbError for the database's own errors. An older
// schema is read as it is.
Table ReadOnlySql(const std::string& path, const std::string& sql, const SqlLimits& limits = {});

}  // namespace jumpsweep::store
