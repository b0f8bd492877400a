// Queries: the `query` filter grammar, and run and sweep lookups (queries.h).
#include "engine/store/queries.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

#include "engine/spec/run_spec.h"
#include "engine/store/stored_input.h"
#include "engine/store/stored_run.h"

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

}  // namespace

Table Queries::Query(const std::string& sweep, const std::vector<std::string>& where,
                     const std::vector<std::string>& columns, const std::string& order_by,
                     int64_t limit) const {
  const Database& db = store_.db();
  const ColumnResolver cols(db);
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
  const int max_pattern = sqlite3_limit(db.handle(), SQLITE_LIMIT_LIKE_PATTERN_LENGTH, -1);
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
  Table t = Select(db, sql, params);
  for (size_t i = 0; i < names.size(); ++i) t.header[i] = Trim(names[i]);
  return t;
}

std::vector<std::string> Queries::QueryColumns() const {
  return ColumnResolver(store_.db()).Allowed();
}

std::string Queries::ResolveKey(const std::string& prefix) const {
  return CheckedRunKey(ResolveKeyIn(store_.db(), prefix));
}

std::optional<std::string> Queries::SpecJson(const std::string& key) const {
  const Database& db = store_.db();
  Statement st(db, "SELECT spec_json FROM runs WHERE key = ?");
  st.Bind(1, key);
  if (!st.Step()) return std::nullopt;
  return st.ColumnText(0);
}

std::vector<std::string> Queries::SweepNames() const {
  const Database& db = store_.db();
  std::vector<std::string> out;
  Statement st(db, "SELECT name FROM sweeps ORDER BY name");
  while (st.Step()) out.push_back(st.ColumnText(0));
  return out;
}

std::vector<std::string> Queries::SweepKeys(const std::string& sweep) const {
  std::vector<std::string> out = SweepKeysIn(store_.db(), sweep);
  for (const std::string& k : out) CheckedRunKey(k);
  return out;
}

}  // namespace jumpsweep::store
