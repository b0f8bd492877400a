// libFuzzer harness: the `query` filter grammar (Queries::Query, --where
// COLUMN OP VALUE, --columns, --order-by, --sweep, --limit) on a real
// database (three runs in a sweep "s", opened read-only like the CLI does).
// The input is lines: "#c a,b" columns, "#o COL" the order, "#s NAME" the
// sweep, "#l N" the limit, any other line one --where expression (at most
// 16). The documented bad-input exception is QueryError; anything else
// (a DbError included: SQL the engine built that SQLite refuses) aborts.
// SQLite's trace hook captures the statement Query prepared. Checked for
// every accepted input:
//   - the statement has one bound parameter per filter, one for the sweep
//     and one for the limit;
//   - every quoted part of its text is an allowlisted column, a result
//     alias, or '$."run.key"'; it has no ';' or comment;
//   - no value ever reaches the SQL: the same filters with a hostile
//     marker appended to every value give the identical statement;
//   - the header is the columns asked for, and there are at most `limit`
//     rows (and at most the database's three).
#include <sqlite3.h>
#include <stdlib.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "engine/spec/run_spec.h"
#include "engine/store/queries.h"
#include "engine/store/run_queue.h"
#include "engine/store/store.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

namespace fs = std::filesystem;
using jumpsweep::store::QueryError;
using jumpsweep::store::Store;
using jumpsweep::store::Table;

// Appended to every --where value: quotes, a comment, a statement break,
// and no operator character (so the column and operator stay the same).
const std::string kMarker = "Zq'\"; --)/*x";

struct Traced {
  std::string sql;
  int params = -1;
};

int OnTrace(unsigned type, void* ctx, void* p, void*) {
  if (type != SQLITE_TRACE_STMT) return 0;
  auto* stmt = static_cast<sqlite3_stmt*>(p);
  const char* sql = sqlite3_sql(stmt);
  if (sql && std::string(sql).find("FROM (SELECT v.*") != std::string::npos) {
    auto* t = static_cast<Traced*>(ctx);
    t->sql = sql;
    t->params = sqlite3_bind_parameter_count(stmt);
  }
  return 0;
}

struct Fixture {
  fs::path dir;
  std::unique_ptr<Store> store;
  std::set<std::string> columns;  // QueryColumns()
  Traced traced;

  Fixture() {
    std::string tmpl = (fs::temp_directory_path() / "jumpsweep_query_fuzz_XXXXXX").string();
    FUZZ_CHECK(mkdtemp(tmpl.data()) != nullptr, "mkdtemp");
    dir = tmpl;
    const std::string path = (dir / "fuzz.db").string();
    {
      Store w = Store::Open(path);
      jumpsweep::store::RunList runs;
      for (const char* keys : {R"({})", R"({"robot": "conventional"})",
                               R"({"task": "broad", "spring.stiffness": 5000})"}) {
        const jumpsweep::RunSpec spec = jumpsweep::ResolveRunSpec(nlohmann::json::parse(keys));
        runs.emplace_back(jumpsweep::RunKey(spec), jumpsweep::CanonicalJson(spec).dump());
      }
      jumpsweep::store::RunQueue(w).RegisterSweep("s", "a sweep", "s.json", runs);
    }
    store = std::make_unique<Store>(Store::Open(path, /*read_only=*/true));
    for (const std::string& c : jumpsweep::store::Queries(*store).QueryColumns()) columns.insert(c);
    sqlite3_trace_v2(store->db().handle(), SQLITE_TRACE_STMT, OnTrace, &traced);
  }
  ~Fixture() {
    store.reset();
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

struct Input {
  std::string sweep, order;
  std::vector<std::string> where, columns;
  int64_t limit = -1;
};

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\n\v\f\r");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\n\v\f\r");
  return s.substr(b, e - b + 1);
}

Input ParseInput(const std::string& text) {
  Input in;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("#c ", 0) == 0) {
      std::istringstream cols(line.substr(3));
      std::string c;
      while (std::getline(cols, c, ',')) in.columns.push_back(c);
    } else if (line.rfind("#o ", 0) == 0) {
      in.order = line.substr(3);
    } else if (line.rfind("#s ", 0) == 0) {
      in.sweep = line.substr(3);
    } else if (line.rfind("#l ", 0) == 0) {
      in.limit = std::strtoll(line.c_str() + 3, nullptr, 10);
    } else if (in.where.size() < 16) {
      in.where.push_back(line);
    }
  }
  return in;
}

// Every quoted part of `sql` is allowlisted; no statement break or comment.
void CheckSqlText(const Fixture& fx, const std::string& sql) {
  const auto& keys = jumpsweep::RunKeyNames();
  for (size_t i = 0; i < sql.size(); ++i) {
    const char c = sql[i];
    if (c == '\'' || c == '"') {
      const size_t end = sql.find(c, i + 1);
      FUZZ_CHECK(end != std::string::npos, "unterminated quote in " + sql);
      const std::string part = sql.substr(i + 1, end - i - 1);
      if (c == '"') {
        bool alias = part.size() > 1 && part[0] == 'c' &&
                     part.find_first_not_of("0123456789", 1) == std::string::npos;
        FUZZ_CHECK(alias || fx.columns.count(part), "quoted identifier \"" + part + "\" in " + sql);
      } else {
        bool key =
            part.size() > 4 && part.compare(0, 3, "$.\"") == 0 && part.back() == '"' &&
            std::find(keys.begin(), keys.end(), part.substr(3, part.size() - 4)) != keys.end();
        FUZZ_CHECK(key, "string literal '" + part + "' in " + sql);
      }
      i = end;
    } else {
      FUZZ_CHECK(c != ';', "';' in " + sql);
      FUZZ_CHECK(sql.compare(i, 2, "--") != 0 && sql.compare(i, 2, "/*") != 0, "comment in " + sql);
    }
  }
}

// Runs the query; false for a QueryError (bad input).
bool RunQuery(Fixture* fx, const Input& in, Table* out, Traced* traced) {
  fx->traced = Traced{};
  try {
    *out = jumpsweep::store::Queries(*fx->store)
               .Query(in.sweep, in.where, in.columns, in.order, in.limit);
  } catch (const QueryError& e) {
    FUZZ_CHECK(std::string(e.what()).size() > 0, "QueryError without a message");
    return false;
  }
  *traced = fx->traced;
  return true;
}

void Check(Fixture* fx, const std::string& text) {
  const Input in = ParseInput(text);
  Table table;
  Traced traced;
  if (!RunQuery(fx, in, &table, &traced)) return;

  FUZZ_CHECK(!traced.sql.empty(), "no query statement was traced");
  const int want = static_cast<int>(in.where.size()) + (in.sweep.empty() ? 0 : 1) + 1;
  FUZZ_CHECK(traced.params == want, std::to_string(traced.params) + " parameters, want " +
                                        std::to_string(want) + ": " + traced.sql);
  CheckSqlText(*fx, traced.sql);
  if (!in.columns.empty()) {
    FUZZ_CHECK(table.header.size() == in.columns.size(), "header size");
    for (size_t i = 0; i < in.columns.size(); ++i) {
      FUZZ_CHECK(table.header[i] == Trim(in.columns[i]), "header " + table.header[i]);
    }
  }
  FUZZ_CHECK(table.rows.size() <= 3, std::to_string(table.rows.size()) + " rows");
  if (in.limit >= 0) FUZZ_CHECK(table.rows.size() <= static_cast<size_t>(in.limit), "limit");
  for (const auto& row : table.rows) FUZZ_CHECK(row.size() == table.header.size(), "row width");

  // The values do not reach the SQL text.
  Input marked = in;
  for (std::string& w : marked.where) w += kMarker;
  Table ignored;
  Traced again;
  FUZZ_CHECK(RunQuery(fx, marked, &ignored, &again), "refused once its values changed");
  FUZZ_CHECK(again.sql == traced.sql,
             "the SQL depends on a value:\n" + traced.sql + "\n" + again.sql);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static Fixture fixture;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    Check(&fixture, text);
  } catch (const std::exception& e) {
    FuzzUnexpected("Queries::Query", &e);
  } catch (...) {
    FuzzUnexpected("Queries::Query", nullptr);
  }
  return 0;
}
