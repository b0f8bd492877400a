// `jumpsweep sql`: one read-only statement on a read-only connection,
// authorizer-guarded and within limits (read_only_sql.h).
#include "engine/store/read_only_sql.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <set>
#include <sstream>

#include "engine/store/migrations.h"

namespace jumpsweep::store {

namespace {

struct AuthState {
  std::string denied;  // the first refused action, for the message
};

const char* ActionName(int action) {
  switch (action) {
    case SQLITE_INSERT:
      return "INSERT";
    case SQLITE_UPDATE:
      return "UPDATE";
    case SQLITE_DELETE:
      return "DELETE";
    case SQLITE_ATTACH:
      return "ATTACH";
    case SQLITE_DETACH:
      return "DETACH";
    case SQLITE_PRAGMA:
      return "PRAGMA";
    case SQLITE_TRANSACTION:
      return "transaction control";
    case SQLITE_SAVEPOINT:
      return "SAVEPOINT";
    default:
      return "schema or data changes";
  }
}

// Introspection pragmas (also as table-valued functions, pragma_table_info
// etc.); none of them has a writing form.
bool IsIntrospectionPragma(const char* name, const char* value) {
  static const std::set<std::string> kAllowed = {
      "table_info",  "table_xinfo",      "table_list",     "index_list",  "index_info",
      "index_xinfo", "foreign_key_list", "function_list",  "pragma_list", "collation_list",
      "module_list", "database_list",    "compile_options"};
  if (!name) return false;
  if (kAllowed.count(name)) return true;
  // PRAGMA user_version (no value) reads; with a value it would write.
  return std::string(name) == "user_version" && value == nullptr;
}

int Authorize(void* user, int action, const char* arg1, const char* arg2, const char*,
              const char*) {
  switch (action) {
    case SQLITE_SELECT:
    case SQLITE_READ:
    case SQLITE_FUNCTION:
    case SQLITE_RECURSIVE:
      return SQLITE_OK;
    case SQLITE_PRAGMA:
      if (IsIntrospectionPragma(arg1, arg2)) return SQLITE_OK;
      break;
    case SQLITE_UPDATE:
      // SQLite reports this when it first connects an eponymous virtual
      // table (json_each, pragma_table_info, ...) in a connection. A real
      // UPDATE of the schema table is refused by SQLite itself, and by the
      // read-only connection, query_only and sqlite3_stmt_readonly.
      if (arg1 && (std::string(arg1) == "sqlite_master" || std::string(arg1) == "sqlite_schema")) {
        return SQLITE_IGNORE;
      }
      break;
    default:
      break;
  }
  auto* state = static_cast<AuthState*>(user);
  if (state->denied.empty()) {
    state->denied = ActionName(action);
    if (action == SQLITE_PRAGMA && arg1) state->denied += std::string(" ") + arg1;
  }
  return SQLITE_DENY;
}

// The time limit, checked by SQLite every few thousand VM instructions.
struct Deadline {
  std::chrono::steady_clock::time_point at;
  bool expired = false;
  static int Check(void* self) {
    auto* d = static_cast<Deadline*>(self);
    if (std::chrono::steady_clock::now() >= d->at) d->expired = true;
    return d->expired ? 1 : 0;  // non-zero interrupts the statement
  }
};

// SQLite's heap limit (process-wide) for the scope, then the previous one.
class HeapLimit {
 public:
  explicit HeapLimit(int64_t bytes) : previous_(sqlite3_hard_heap_limit64(bytes)) {}
  ~HeapLimit() { sqlite3_hard_heap_limit64(previous_); }
  HeapLimit(const HeapLimit&) = delete;
  HeapLimit& operator=(const HeapLimit&) = delete;

 private:
  sqlite3_int64 previous_;
};

constexpr int64_t kHeapMarginBytes = int64_t{64} << 20;  // SQLite's heap beyond max_bytes

}  // namespace

Table ReadOnlySql(const std::string& path, const std::string& sql, const SqlLimits& limits) {
  Deadline deadline{std::chrono::steady_clock::now() +
                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                        std::chrono::duration<double>(limits.timeout_s))};
  const HeapLimit heap(limits.max_bytes + kHeapMarginBytes);
  Database db(path, /*read_only=*/true);
  // Like every command: a newer schema is refused (its tables may mean
  // something else), and so is a file that is not a jumpsweep database. An
  // older schema is read as it is.
  const int version = SchemaVersion(db);
  CheckNotNewer(version);
  if (version == 0) throw DbInputError(path + " is not a jumpsweep database (schema version 0)");
  db.Exec("PRAGMA query_only = ON");
  // Resource limits: the time (a progress handler), any one value's size,
  // SQLite's heap (which holds the sorter and temporary tables too, instead
  // of temporary files), and below, the result's rows and bytes.
  db.Exec("PRAGMA temp_store = MEMORY");
  sqlite3_limit(db.handle(), SQLITE_LIMIT_LENGTH,
                static_cast<int>(std::clamp<int64_t>(limits.max_bytes, 1024, 1000000000)));
  sqlite3_progress_handler(db.handle(), 4000, Deadline::Check, &deadline);
  AuthState auth;
  sqlite3_set_authorizer(db.handle(), Authorize, &auth);
  const auto mib = [](int64_t bytes) { return std::to_string(bytes >> 20) + " MiB"; };
  auto too_long = [&] {
    std::ostringstream s;
    s << "the statement ran past the time limit of " << limits.timeout_s
      << " s (--timeout); narrow it (WHERE, LIMIT) or raise the limit";
    return QueryError(s.str());
  };
  // The statement's own errors (syntax, unknown names, refused actions,
  // limits) are bad input; the database's (corruption, I/O, locks) are
  // DbError.
  auto fail = [&](int rc) {
    if (!auth.denied.empty()) {
      throw QueryError("jumpsweep sql is read-only: " + auth.denied + " is not allowed");
    }
    const std::string why = sqlite3_errmsg(db.handle());
    if (rc == SQLITE_INTERRUPT && deadline.expired) throw too_long();
    if (rc == SQLITE_NOMEM) {
      throw QueryError("the statement needs more memory than jumpsweep sql allows SQLite (" +
                       mib(limits.max_bytes + kHeapMarginBytes) +
                       ": --max-bytes plus 64 MiB); narrow it or raise --max-bytes");
    }
    if (rc == SQLITE_TOOBIG) {
      throw QueryError(why + ": a value may be at most " + std::to_string(limits.max_bytes) +
                       " bytes (--max-bytes)");
    }
    if (rc == SQLITE_ERROR || rc == SQLITE_AUTH || rc == SQLITE_RANGE || rc == SQLITE_MISMATCH) {
      throw QueryError(why);
    }
    throw DbError(why, rc);
  };
  sqlite3_stmt* raw = nullptr;
  const char* tail = nullptr;
  if (const int rc = sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &raw, &tail);
      rc != SQLITE_OK) {
    fail(rc);
  }
  std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> stmt(raw, sqlite3_finalize);
  if (!stmt) throw QueryError("no SQL statement given");
  // Whatever follows must be whitespace or comments: preparing it must
  // yield no statement.
  sqlite3_stmt* extra = nullptr;
  const int rc = sqlite3_prepare_v2(db.handle(), tail, -1, &extra, nullptr);
  if (extra) sqlite3_finalize(extra);
  if (rc != SQLITE_OK || extra) {
    throw QueryError("jumpsweep sql runs exactly one statement; found more after: " +
                     std::string(sql.c_str(), tail));
  }
  if (!sqlite3_stmt_readonly(stmt.get())) {
    throw QueryError("jumpsweep sql is read-only: the statement would change the database");
  }
  Table t;
  const int n = sqlite3_column_count(stmt.get());
  for (int i = 0; i < n; ++i) t.header.push_back(sqlite3_column_name(stmt.get(), i));
  int64_t bytes = 0;  // the result in memory, about
  for (;;) {
    const int step = sqlite3_step(stmt.get());
    if (step == SQLITE_DONE) break;
    if (step != SQLITE_ROW) fail(step);
    if (static_cast<int64_t>(t.rows.size()) >= limits.max_rows) {
      throw QueryError("the result has more than " + std::to_string(limits.max_rows) +
                       " rows (--max-rows); narrow it (WHERE, LIMIT) or raise the limit");
    }
    if (Deadline::Check(&deadline)) throw too_long();
    bytes += static_cast<int64_t>(sizeof(std::vector<Value>) + n * sizeof(Value));
    std::vector<Value> row;
    for (int i = 0; i < n; ++i) {
      switch (sqlite3_column_type(stmt.get(), i)) {
        case SQLITE_NULL:
          row.emplace_back(nullptr);
          break;
        case SQLITE_INTEGER:
          row.emplace_back(static_cast<int64_t>(sqlite3_column_int64(stmt.get(), i)));
          break;
        case SQLITE_FLOAT:
          row.emplace_back(sqlite3_column_double(stmt.get(), i));
          break;
        default: {
          const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt.get(), i));
          const int size = sqlite3_column_bytes(stmt.get(), i);
          bytes += size;
          if (bytes > limits.max_bytes) break;
          row.emplace_back(std::string(p ? p : "", size));
        }
      }
    }
    if (bytes > limits.max_bytes) {
      throw QueryError(
          "the result is larger than " + std::to_string(limits.max_bytes) +
          " bytes (--max-bytes); narrow it (columns, WHERE, LIMIT) or raise the limit");
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace jumpsweep::store
