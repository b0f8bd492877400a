// Small RAII wrappers over the SQLite C API (in the spirit of SQLiteCpp):
// Database, Statement, Transaction. Every SQLite error goes through Check()
// and becomes a store::DbError carrying sqlite's message.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <optional>
#include <variant>
#include <vector>

namespace jumpsweep::store {

// A database error (SQLite's message, or the store's own, e.g. a schema
// version mismatch). code() is the SQLite result code, or SQLITE_ERROR.
class DbError : public std::runtime_error {
 public:
  explicit DbError(const std::string& message, int code = SQLITE_ERROR)
      : std::runtime_error(message), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

// The database file is unusable as given: missing (read-only), not an
// SQLite file, not a jumpsweep database, or of a schema version this binary
// does not read. Nothing was written. The CLI maps it to exit code 2 (bad
// input); every other DbError (I/O, disk full, read-only storage for a
// writing command, corruption, lock timeouts) to 4.
class DbInputError : public DbError {
 public:
  using DbError::DbError;
};

// Bad user input to a query (unknown column, malformed filter, unknown
// sweep or run). The CLI maps it to exit code 2.
class QueryError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Throws DbError with sqlite3_errmsg(db) unless rc is OK, ROW or DONE.
// `what`, when given, prefixes the message ("what: message").
void Check(int rc, sqlite3* db, const char* what = nullptr);

// One cell: NULL, integer, real or text (blobs are read as text).
using Value = std::variant<std::nullptr_t, int64_t, double, std::string>;

// Header + rows, as returned by queries.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<Value>> rows;
};

// NULL -> "", numbers in shortest round-trip form, text as is.
std::string ValueToString(const Value& v);

// A number (an integer widened), else nullopt (NULL or text).
std::optional<double> ValueToDouble(const Value& v);
// The same, NaN for NULL or text.
double ValueToNumber(const Value& v);

// Unix time, s.
double NowUnix();

class Database {
 public:
  // Read-write opens create the file; read-only opens require it to exist.
  // Either way: busy_timeout 30 s, foreign_keys ON; nothing is written (a
  // writer calls EnableWal once it knows the file is its own). Read-only
  // opens work on
  // read-only storage too (a WAL database without pending -wal changes is
  // then read as immutable) and leave no -wal and -shm files behind where
  // they could be removed. Throws DbInputError for a path that is not a
  // database file, DbError otherwise (read-write on read-only storage, ...).
  Database(const std::string& path, bool read_only);
  ~Database();
  Database(Database&& other) noexcept;
  Database& operator=(Database&& other) noexcept;
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  sqlite3* handle() const { return db_; }
  const std::string& path() const { return path_; }
  bool read_only() const { return read_only_; }

  // journal_mode WAL (persistent: it changes the file) and synchronous
  // NORMAL, for a writer.
  void EnableWal();

  // Runs one or more statements without results (sqlite3_exec).
  void Exec(const std::string& sql);
  // Rows changed by the last INSERT/UPDATE/DELETE.
  int Changes() const { return sqlite3_changes(db_); }

 private:
  void Close();

  sqlite3* db_ = nullptr;
  sqlite3* janitor_ = nullptr;  // read-only opens: see the constructor
  std::string path_;
  bool read_only_ = false;
};

class Statement {
 public:
  // Prepares the first statement of `sql`; throws if sql holds more.
  Statement(const Database& db, const std::string& sql);
  ~Statement();
  Statement(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Parameters are 1-based. NaN doubles bind as NULL.
  Statement& Bind(int index, int64_t value);
  Statement& Bind(int index, int value) { return Bind(index, static_cast<int64_t>(value)); }
  Statement& Bind(int index, double value);
  Statement& Bind(int index, const std::string& value);
  Statement& Bind(int index, const char* value) { return Bind(index, std::string(value)); }
  Statement& Bind(int index, const Value& value);
  Statement& BindNull(int index);
  // Binds a possibly empty string; empty binds NULL.
  Statement& BindTextOrNull(int index, const std::string& value);
  // Binds a value read from another statement (any connection), keeping its type.
  Statement& BindValue(int index, sqlite3_value* value);

  // true: a row is available; false: done. Throws on error.
  bool Step();
  // Steps to completion (for statements without rows).
  void Run();
  // Resets to run again and clears the bindings.
  void Reset();

  int ColumnCount() const { return sqlite3_column_count(stmt_); }
  std::string ColumnName(int i) const { return sqlite3_column_name(stmt_, i); }
  bool IsNull(int i) const { return sqlite3_column_type(stmt_, i) == SQLITE_NULL; }
  int64_t ColumnInt64(int i) const { return sqlite3_column_int64(stmt_, i); }
  // NULL reads as NaN.
  double ColumnDouble(int i) const;
  // NULL reads as "".
  std::string ColumnText(int i) const;
  Value ColumnValue(int i) const;
  sqlite3_value* RawColumn(int i) const { return sqlite3_column_value(stmt_, i); }

  sqlite3_stmt* handle() const { return stmt_; }

 private:
  sqlite3* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
};

// BEGIN IMMEDIATE (takes the write lock now). Rolls back in the destructor
// unless committed. BEGIN and COMMIT retry SQLITE_BUSY with backoff for up
// to ~60 s in total (on top of the 30 s busy timeout), so concurrent
// writers wait for each other instead of failing with "database is locked".
class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void Commit();

 private:
  Database& db_;
  bool active_ = false;
};

// Runs trusted SQL (the store's own, and its tests'), `params` bound to
// ?1, ?2, ... in order: the statement's column names and every row.
Table Select(const Database& db, const std::string& sql, const std::vector<Value>& params = {});

// SQL text of a statement's parts: n parameters "?, ?, ..."; the names
// double-quoted, comma-separated.
std::string Placeholders(size_t n);
std::string ColumnList(const std::vector<std::string>& names);

// The column names of a table or view, in order.
std::vector<std::string> ColumnsOf(const Database& db, const std::string& table);

}  // namespace jumpsweep::store
