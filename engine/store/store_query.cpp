// Store: the `query` filter grammar, trusted selects, and `jumpsweep sql`
// (read-only, authorizer-guarded).
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <set>
#include <sstream>

#include "engine/spec/run_spec.h"
#include "engine/store/migrations.h"
#include "engine/store/store.h"

namespace jumpsweep::store {

namespace {

const std::vector<std::string> kDefaultColumns = {
    "key",       "task",       "robot",         "stiffness",       "activation_angle_deg",
    "masses",    "status",     "jump_height_m", "jump_distance_m", "takeoff_time_s",
    "objective", "wall_time_s"};

std::string Trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

// A number if all of `text` parses as one (integers exactly), else text.
Value ParseValue(const std::string& text) {
  if (!text.empty()) {
    const char* begin = text.c_str();
    char* end = nullptr;
    errno = 0;
    const long long i = std::strtoll(begin, &end, 10);
    if (*end == '\0' && errno == 0) return static_cast<int64_t>(i);
    const double d = std::strtod(begin, &end);
    if (*end == '\0' && std::isfinite(d) && !std::isspace(static_cast<unsigned char>(text[0]))) {
      return d;
    }
  }
  return text;
}

bool IsPlainName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
  });
}

// Maps user column names to SQL over the query's row source `q`. Only
// allowlisted names ever reach the SQL text.
class ColumnResolver {
 public:
  explicit ColumnResolver(const Database& db) {
    run_cols_ = ColumnsOf(db, "v_runs");
    for (const std::string& c : ColumnsOf(db, "v_results")) {
      allowed_.insert(c);
      if (std::find(run_cols_.begin(), run_cols_.end(), c) == run_cols_.end()) {
        result_cols_.push_back(c);
      }
    }
    allowed_.insert("key");
  }

  std::string Expr(const std::string& name) const {
    if (allowed_.count(name)) return "q.\"" + name + "\"";
    const auto& keys = RunKeyNames();
    if (IsPlainName(name) && std::find(keys.begin(), keys.end(), name) != keys.end()) {
      return "json_extract(q.spec_json__, '$.\"" + name + "\"')";
    }
    std::string known;
    for (const std::string& c : allowed_) known += (known.empty() ? "" : ", ") + c;
    throw QueryError("unknown column '" + name + "' (columns: " + known +
                     ", or a run key such as spring.stiffness)");
  }

  // Every run left-joined with its results, plus the spec JSON.
  std::string Source() const {
    std::string s = "SELECT v.*, r.spec_json AS spec_json__";
    for (const std::string& c : result_cols_) s += ", s.\"" + c + "\"";
    return s +
           " FROM v_runs AS v JOIN runs AS r ON r.key = v.key "
           "LEFT JOIN results AS s ON s.run_key = v.key";
  }

  std::vector<std::string> Allowed() const { return {allowed_.begin(), allowed_.end()}; }

 private:
  std::vector<std::string> run_cols_, result_cols_;
  std::set<std::string> allowed_;
};

struct Filter {
  std::string column, op;  // op: SQL operator
  Value value;
};

Filter ParseFilter(const std::string& expr) {
  const size_t pos = expr.find_first_of("=!<>~");
  const std::string usage =
      "bad filter '" + expr + "': expected COLUMN OP VALUE, OP one of = != < <= > >= ~";
  if (pos == std::string::npos) throw QueryError(usage);
  Filter f;
  f.column = Trim(expr.substr(0, pos));
  if (f.column.empty()) throw QueryError(usage);
  const char c = expr[pos], next = pos + 1 < expr.size() ? expr[pos + 1] : '\0';
  size_t len = 1;
  if (c == '!' && next == '=') {
    f.op = "<>", len = 2;
  } else if (c == '!') {
    throw QueryError(usage);
  } else if ((c == '<' || c == '>') && next == '=') {
    f.op = std::string(1, c) + "=", len = 2;
  } else if (c == '=' && next == '=') {
    f.op = "=", len = 2;
  } else {
    f.op = c == '~' ? "LIKE" : std::string(1, c);
  }
  std::string value = Trim(expr.substr(pos + len));
  if (value.size() >= 2 && (value.front() == '\'' || value.front() == '"') &&
      value.back() == value.front()) {
    f.value = value.substr(1, value.size() - 2);  // quoted: always text
  } else {
    f.value = ParseValue(value);
  }
  return f;
}

Table RunToTable(Statement& st) {
  Table t;
  for (int i = 0; i < st.ColumnCount(); ++i) t.header.push_back(st.ColumnName(i));
  while (st.Step()) {
    std::vector<Value> row;
    row.reserve(t.header.size());
    for (int i = 0; i < st.ColumnCount(); ++i) row.push_back(st.ColumnValue(i));
    t.rows.push_back(std::move(row));
  }
  return t;
}

// ---- ReadOnlySql's authorizer ----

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

}  // namespace

Table Store::Query(const std::string& sweep, const std::vector<std::string>& where,
                   const std::vector<std::string>& columns, const std::string& order_by,
                   int64_t limit) const {
  const ColumnResolver cols(db_);
  const std::vector<std::string>& names = columns.empty() ? kDefaultColumns : columns;
  std::string sql = "SELECT ";
  for (size_t i = 0; i < names.size(); ++i) {
    sql += (i ? ", " : "") + cols.Expr(Trim(names[i])) + " AS \"c" + std::to_string(i) + "\"";
  }
  sql += " FROM (" + cols.Source() + ") AS q";
  std::vector<Value> params;
  if (!sweep.empty()) {
    SweepKeys(sweep);  // throws QueryError for an unknown sweep
    sql += " JOIN sweep_runs AS sr ON sr.run_key = q.key AND sr.sweep_name = ?";
    params.push_back(sweep);
  }
  // SQLite fails a statement whose LIKE pattern is longer than this (an
  // error of the database, exit 4): it is the user's filter (exit 2).
  const int max_pattern = sqlite3_limit(db_.handle(), SQLITE_LIMIT_LIKE_PATTERN_LENGTH, -1);
  for (size_t i = 0; i < where.size(); ++i) {
    const Filter f = ParseFilter(where[i]);
    const auto* text = std::get_if<std::string>(&f.value);
    if (f.op == "LIKE" && text && text->size() > static_cast<size_t>(max_pattern)) {
      throw QueryError("bad filter on '" + f.column + "': a ~ pattern of " +
                       std::to_string(text->size()) + " bytes, more than SQLite's limit of " +
                       std::to_string(max_pattern));
    }
    sql += (i ? " AND " : " WHERE ") + cols.Expr(f.column) + " " + f.op + " ?";
    params.push_back(f.value);
  }
  if (!order_by.empty()) {
    const bool desc = order_by[0] == '-';
    sql += " ORDER BY " + cols.Expr(Trim(desc ? order_by.substr(1) : order_by)) +
           (desc ? " DESC" : " ASC") + ", q.key";
  } else {
    sql += sweep.empty() ? " ORDER BY q.key" : " ORDER BY sr.position, q.key";
  }
  sql += " LIMIT ?";
  params.push_back(limit);
  Table t = Select(sql, params);
  for (size_t i = 0; i < names.size(); ++i) t.header[i] = Trim(names[i]);
  return t;
}

std::vector<std::string> Store::QueryColumns() const { return ColumnResolver(db_).Allowed(); }

Table Store::Select(const std::string& sql, const std::vector<Value>& params) const {
  Statement st(db_, sql);
  for (size_t i = 0; i < params.size(); ++i) st.Bind(static_cast<int>(i) + 1, params[i]);
  return RunToTable(st);
}

namespace {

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

Table Store::ReadOnlySql(const std::string& path, const std::string& sql, const SqlLimits& limits) {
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
