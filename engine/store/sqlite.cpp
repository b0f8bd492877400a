#include "engine/store/sqlite.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

namespace jumpsweep::store {

namespace {

constexpr int kBusyTimeoutMs = 30000;      // per statement, inside SQLite
constexpr double kBusyRetryTotalS = 60.0;  // our retries on top, s

bool IsBusy(int rc) { return (rc & 0xff) == SQLITE_BUSY || (rc & 0xff) == SQLITE_LOCKED; }

// Runs `sql` (no rows), retrying SQLITE_BUSY with backoff for ~60 s.
int ExecRetryingBusy(sqlite3* db, const char* sql) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(kBusyRetryTotalS);
  int delay_ms = 5;
  for (;;) {
    const int rc = sqlite3_exec(db, sql, nullptr, nullptr, nullptr);
    if (!IsBusy(rc) || std::chrono::steady_clock::now() >= deadline) return rc;
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    delay_ms = std::min(delay_ms * 2, 500);
  }
}

}  // namespace

void Check(int rc, sqlite3* db, const char* what) {
  if (rc == SQLITE_OK || rc == SQLITE_ROW || rc == SQLITE_DONE) return;
  std::string msg = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  if (what) msg = std::string(what) + ": " + msg;
  throw DbError(msg, rc);
}

std::optional<double> ValueToDouble(const Value& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<int64_t>(&v)) return static_cast<double>(*i);
  return std::nullopt;
}

double ValueToNumber(const Value& v) { return ValueToDouble(v).value_or(NAN); }

std::string ValueToString(const Value& v) {
  if (std::holds_alternative<std::nullptr_t>(v)) return "";
  if (const auto* i = std::get_if<int64_t>(&v)) return std::to_string(*i);
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  const double d = std::get<double>(v);
  char buf[32];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, d);
    if (std::strtod(buf, nullptr) == d) break;
  }
  return buf;
}

double NowUnix() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

// ---- Database ----

namespace {

// A SQLite URI for a file path with `query` (e.g. "mode=ro"): the path made
// absolute and percent-encoded, so '?', '#' and '%' in it stay part of it.
std::string UriOf(const std::string& path, const char* query) {
  const std::string abs = std::filesystem::absolute(path).string();
  std::string uri = "file://";  // empty authority, then the absolute path
  for (const unsigned char c : abs) {
    if (std::isalnum(c) || std::strchr("/-._~", c)) {
      uri += static_cast<char>(c);
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      uri += buf;
    }
  }
  return uri + "?" + query;
}

std::string DirectoryOf(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

// Whether SQLite may write here: the file and its directory (where the -wal
// and -shm files live).
bool WritableLocation(const std::string& path) {
  return ::access(path.c_str(), W_OK) == 0 && ::access(DirectoryOf(path).c_str(), W_OK) == 0;
}

sqlite3* OpenHandle(const std::string& name, int flags, const std::string& path) {
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(name.c_str(), &db, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close_v2(db);
    throw DbError("cannot open database " + path + ": " + msg, rc);
  }
  sqlite3_extended_result_codes(db, 0);
  sqlite3_busy_timeout(db, kBusyTimeoutMs);
  return db;
}

// SQLite reads the file lazily: reading its schema makes it open the file
// (and a WAL database its -wal and -shm) now.
int Probe(sqlite3* db) {
  return sqlite3_exec(db, "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr);
}

}  // namespace

Database::Database(const std::string& path, bool read_only) : path_(path), read_only_(read_only) {
  struct stat st;
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (read_only && !exists) throw DbInputError("no database at " + path, SQLITE_CANTOPEN);
  // A directory cannot be opened; a FIFO or a device would block or never
  // end (SQLite reads them as files).
  if (exists && S_ISDIR(st.st_mode)) {
    throw DbInputError(path + " is a directory, not a database file", SQLITE_CANTOPEN);
  }
  if (exists && !S_ISREG(st.st_mode)) {
    throw DbInputError(path + " is not a regular file (a FIFO, device or socket), not a database",
                       SQLITE_CANTOPEN);
  }
  if (!read_only && !exists && ::access(DirectoryOf(path).c_str(), W_OK) != 0) {
    if (errno == ENOENT) {
      throw DbInputError("cannot create " + path + ": there is no directory " + DirectoryOf(path),
                         SQLITE_CANTOPEN);
    }
    throw DbError("cannot create " + path + ": its directory " + DirectoryOf(path) +
                      " is not writable (" + std::strerror(errno) + ")",
                  SQLITE_CANTOPEN);
  }
  try {
    if (!read_only) {
      db_ = OpenHandle(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, path);
    } else {
      // Reads never write: a read-only connection (mode=ro). In WAL mode
      // it cannot remove the -wal and -shm files it makes SQLite create, so
      // where writing is possible a second, read-write connection that runs
      // nothing opens first and closes last: when it is the file's last
      // connection, SQLite checkpoints and removes them, as after a writer.
      if (WritableLocation(path)) {
        janitor_ = OpenHandle(path, SQLITE_OPEN_READWRITE, path);
        Probe(janitor_);  // joins the WAL, if any; its errors show below
      }
      db_ = OpenHandle(UriOf(path, "mode=ro"), SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, path);
    }
    int probe = Probe(db_);
    if (read_only && !janitor_ && (probe == SQLITE_CANTOPEN || probe == SQLITE_READONLY)) {
      // Read-only storage: a WAL database needs its -shm index, which
      // SQLite cannot create here. Without pending changes in a -wal the
      // file alone is the database: read it as immutable (no locks, no
      // -shm). With them, the file alone would be stale: refuse.
      struct stat wal;
      if (::stat((path + "-wal").c_str(), &wal) == 0 && wal.st_size > 0) {
        throw DbError("cannot read " + path + " on read-only storage: " + path +
                          "-wal holds changes not yet in the database file and SQLite cannot "
                          "create its -shm index here; copy the database with its -wal to "
                          "writable storage, or open it once where it is writable",
                      probe);
      }
      sqlite3_close_v2(db_);
      db_ = nullptr;
      db_ = OpenHandle(UriOf(path, "immutable=1"), SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, path);
      probe = Probe(db_);
    }
    if (probe == SQLITE_NOTADB) throw DbInputError(path + " is not an SQLite database", probe);
    if (!read_only && (probe == SQLITE_CANTOPEN || probe == SQLITE_READONLY ||
                       sqlite3_db_readonly(db_, "main") == 1)) {
      throw DbError("cannot write to " + path + ": it (or its directory, where SQLite keeps " +
                        path + "-wal and -shm) is read-only",
                    SQLITE_READONLY);
    }
    Check(probe, db_, path.c_str());
    Exec("PRAGMA foreign_keys = ON");
  } catch (...) {
    Close();
    throw;
  }
}

void Database::EnableWal() {
  // Switching to WAL needs a brief exclusive lock; retry if another
  // process is opening the same file right now.
  Check(ExecRetryingBusy(db_, "PRAGMA journal_mode = WAL"), db_, path_.c_str());
  Exec("PRAGMA synchronous = NORMAL");
}

void Database::Close() {
  if (db_) sqlite3_close_v2(db_);
  if (janitor_) sqlite3_close_v2(janitor_);  // after db_: the last connection
  db_ = janitor_ = nullptr;
}

Database::~Database() { Close(); }

Database::Database(Database&& other) noexcept
    : db_(other.db_),
      janitor_(other.janitor_),
      path_(std::move(other.path_)),
      read_only_(other.read_only_) {
  other.db_ = other.janitor_ = nullptr;
}

Database& Database::operator=(Database&& other) noexcept {
  if (this != &other) {
    Close();
    db_ = other.db_;
    janitor_ = other.janitor_;
    path_ = std::move(other.path_);
    read_only_ = other.read_only_;
    other.db_ = other.janitor_ = nullptr;
  }
  return *this;
}

void Database::Exec(const std::string& sql) {
  char* err = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    const std::string msg = err ? err : sqlite3_errstr(rc);
    sqlite3_free(err);
    throw DbError(msg, rc);
  }
}

// ---- Statement ----

Statement::Statement(const Database& db, const std::string& sql) : db_(db.handle()) {
  const char* tail = nullptr;
  Check(sqlite3_prepare_v2(db_, sql.c_str(), static_cast<int>(sql.size()) + 1, &stmt_, &tail), db_);
  if (!stmt_) throw DbError("empty SQL statement");
  while (tail && *tail && std::isspace(static_cast<unsigned char>(*tail))) ++tail;
  if (tail && *tail) {
    sqlite3_finalize(stmt_);
    stmt_ = nullptr;
    throw DbError("more than one SQL statement in: " + sql);
  }
}

Statement::~Statement() {
  if (stmt_) sqlite3_finalize(stmt_);
}

Statement::Statement(Statement&& other) noexcept : db_(other.db_), stmt_(other.stmt_) {
  other.stmt_ = nullptr;
}

Statement& Statement::Bind(int index, int64_t value) {
  Check(sqlite3_bind_int64(stmt_, index, value), db_);
  return *this;
}

Statement& Statement::Bind(int index, double value) {
  if (std::isnan(value)) return BindNull(index);
  Check(sqlite3_bind_double(stmt_, index, value), db_);
  return *this;
}

Statement& Statement::Bind(int index, const std::string& value) {
  Check(sqlite3_bind_text(stmt_, index, value.data(), static_cast<int>(value.size()),
                          SQLITE_TRANSIENT),
        db_);
  return *this;
}

Statement& Statement::Bind(int index, const Value& value) {
  if (const auto* i = std::get_if<int64_t>(&value)) return Bind(index, *i);
  if (const auto* d = std::get_if<double>(&value)) return Bind(index, *d);
  if (const auto* s = std::get_if<std::string>(&value)) return Bind(index, *s);
  return BindNull(index);
}

Statement& Statement::BindNull(int index) {
  Check(sqlite3_bind_null(stmt_, index), db_);
  return *this;
}

Statement& Statement::BindTextOrNull(int index, const std::string& value) {
  return value.empty() ? BindNull(index) : Bind(index, value);
}

Statement& Statement::BindValue(int index, sqlite3_value* value) {
  Check(sqlite3_bind_value(stmt_, index, value), db_);
  return *this;
}

bool Statement::Step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  Check(rc, db_);
  return false;
}

void Statement::Run() {
  while (Step()) {
  }
}

void Statement::Reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

double Statement::ColumnDouble(int i) const {
  return IsNull(i) ? std::nan("") : sqlite3_column_double(stmt_, i);
}

std::string Statement::ColumnText(int i) const {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, i));
  return p ? std::string(p, sqlite3_column_bytes(stmt_, i)) : std::string();
}

Value Statement::ColumnValue(int i) const {
  switch (sqlite3_column_type(stmt_, i)) {
    case SQLITE_NULL:
      return nullptr;
    case SQLITE_INTEGER:
      return static_cast<int64_t>(sqlite3_column_int64(stmt_, i));
    case SQLITE_FLOAT:
      return sqlite3_column_double(stmt_, i);
    default:
      return ColumnText(i);
  }
}

// ---- Transaction ----

Transaction::Transaction(Database& db) : db_(db) {
  Check(ExecRetryingBusy(db_.handle(), "BEGIN IMMEDIATE"), db_.handle(), "BEGIN IMMEDIATE");
  active_ = true;
}

Transaction::~Transaction() {
  if (active_) sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);  // never throws
}

void Transaction::Commit() {
  Check(ExecRetryingBusy(db_.handle(), "COMMIT"), db_.handle(), "COMMIT");
  active_ = false;
}

std::string Placeholders(size_t n) {
  std::string s;
  for (size_t i = 0; i < n; ++i) s += i ? ", ?" : "?";
  return s;
}

std::string ColumnList(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) s += (i ? ", \"" : "\"") + names[i] + "\"";
  return s;
}

std::vector<std::string> ColumnsOf(const Database& db, const std::string& table) {
  std::vector<std::string> cols;
  Statement st(db, "SELECT name FROM pragma_table_info(?) ORDER BY cid");
  st.Bind(1, table);
  while (st.Step()) cols.push_back(st.ColumnText(0));
  return cols;
}

Table Select(const Database& db, const std::string& sql, const std::vector<Value>& params) {
  Statement st(db, sql);
  for (size_t i = 0; i < params.size(); ++i) st.Bind(static_cast<int>(i) + 1, params[i]);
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

}  // namespace jumpsweep::store
