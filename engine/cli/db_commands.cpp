// Database commands: status, query, export, sql, merge.
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "engine/cli/args.h"
#include "engine/cli/commands.h"
#include "engine/common/host.h"
#include "engine/sim/timeseries.h"
#include "engine/store/merge.h"
#include "engine/store/queries.h"
#include "engine/store/read_only_sql.h"
#include "engine/store/results.h"
#include "engine/store/run_queue.h"
#include "engine/store/store.h"
#include "engine/store/stored_input.h"
#include "engine/store/sweep_status.h"

namespace jumpsweep::cli {
namespace {

store::Store OpenExisting(const std::string& flag, bool read_only = true) {
  const std::string path = DatabasePath(flag);
  if (!std::filesystem::exists(path)) throw UsageError("no database at '" + path + "'");
  return store::Store::Open(path, read_only);
}

void PrintTable(const store::Table& t, const std::string& format) {
  using store::ValueToString;
  if (format == "json") {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : t.rows) {
      nlohmann::json o = nlohmann::json::object();
      for (size_t i = 0; i < t.header.size(); ++i) {
        std::visit([&](const auto& v) {
          using V = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<V, std::nullptr_t>) o[t.header[i]] = nullptr;
          else o[t.header[i]] = v;
        }, r[i]);
      }
      rows.push_back(o);
    }
    std::cout << rows.dump(2) << "\n";
    return;
  }
  if (format == "csv") {
    for (size_t i = 0; i < t.header.size(); ++i) std::cout << (i ? "," : "") << t.header[i];
    std::cout << "\n";
    for (const auto& r : t.rows) {
      for (size_t i = 0; i < r.size(); ++i) {
        std::string s = ValueToString(r[i]);
        if (s.find_first_of(",\"\n") != std::string::npos) {
          std::string q = "\"";
          for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
          s = q + "\"";
        }
        std::cout << (i ? "," : "") << s;
      }
      std::cout << "\n";
    }
    return;
  }
  std::vector<size_t> w(t.header.size());
  for (size_t i = 0; i < t.header.size(); ++i) w[i] = t.header[i].size();
  for (const auto& r : t.rows)
    for (size_t i = 0; i < r.size(); ++i) w[i] = std::max(w[i], std::min<size_t>(ValueToString(r[i]).size(), 40));
  for (size_t i = 0; i < t.header.size(); ++i) std::cout << (i ? "  " : "") << std::left << std::setw(w[i]) << t.header[i];
  std::cout << "\n";
  for (const auto& r : t.rows) {
    for (size_t i = 0; i < r.size(); ++i) {
      std::string s = ValueToString(r[i]);
      if (s.size() > 40) s = s.substr(0, 37) + "...";
      std::cout << (i ? "  " : "") << std::left << std::setw(w[i]) << s;
    }
    std::cout << "\n";
  }
  std::cout << std::right << "(" << t.rows.size() << " rows)\n";
}

void CheckFormat(const std::string& f, std::initializer_list<const char*> ok) {
  for (const char* o : ok) if (f == o) return;
  throw UsageError("unknown --format '" + f + "'");
}

}  // namespace

void AddDbCommands(CLI::App& app, CommandFn* run) {
  {  // status
    auto db = std::make_shared<std::string>();
    auto sweep = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand("status", "Runs per sweep by status, failures, time, shards");
    cmd->add_option("--db", *db, "Database file");
    cmd->add_option("--sweep", *sweep, "Only this sweep");
    cmd->callback([=] {
      *run = [=] {
        store::Store s = OpenExisting(*db);
        for (const auto& st : store::SweepStatuses(s, *sweep, HostName())) {
          std::cout << "sweep " << (st.name.empty() ? "(none)" : st.name)
                    << (st.title.empty() ? "" : ": " + st.title) << "\n  " << st.total << " runs:";
          for (const auto& [k, n] : st.counts) std::cout << " " << k << " " << n;
          std::cout << "\n  time spent: " << std::fixed << std::setprecision(1) << st.wall_time_s << " s";
          if (st.stale_running) std::cout << ", " << st.stale_running << " running with an expired lease (will be reclaimed)";
          std::cout << "\n";
          if (st.dead_local_running) {
            std::cout
                << "  warning: " << st.dead_local_running
                << " run(s) 'running' under the lease of a process on this host that is gone (pid";
            for (int64_t pid : st.dead_local_pids) std::cout << " " << pid;
            std::cout << "): killed? The next `jumpsweep run` here reclaims them at once\n";
          }
          if (!st.workers.empty()) {
            std::cout << "  by shard/host:\n";
            for (const auto& w : st.workers) {
              std::cout << "    shard " << (w.shard.empty() ? "-" : w.shard) << " on " << (w.host.empty() ? "-" : w.host)
                        << ": " << w.finished << " finished, " << w.running << " running, " << w.wall_time_s << " s\n";
            }
          }
          for (const auto& f : st.failures) std::cout << "  failed " << f.key_prefix << ": " << f.error << "\n";
        }
        return kExitOk;
      };
    });
  }
  {  // query
    struct A { std::string db, sweep, format = "table", order; std::vector<std::string> where, columns; int64_t limit = -1; };
    auto a = std::make_shared<A>();
    CLI::App* cmd = app.add_subcommand("query", "Filter runs and results (values bound as parameters)");
    cmd->add_option("--db", a->db, "Database file");
    cmd->add_option("--sweep", a->sweep, "Only this sweep");
    cmd->add_option("--where", a->where, "COLUMN OP VALUE, OP in = != < <= > >= ~ (repeatable, ANDed)");
    cmd->add_option("--columns", a->columns, "Columns to show")->delimiter(',');
    cmd->add_option("--order-by", a->order, "Column to sort by (-col: descending)");
    cmd->add_option("--limit", a->limit, "At most this many rows");
    cmd->add_option("--format", a->format, "table, csv or json");
    cmd->callback([=] {
      *run = [=] {
        CheckFormat(a->format, {"table", "csv", "json"});
        store::Store s = OpenExisting(a->db);
        try {
          PrintTable(store::Queries(s).Query(a->sweep, a->where, a->columns, a->order, a->limit),
                     a->format);
        } catch (const store::QueryError& e) {
          throw UsageError(e.what());
        }
        return kExitOk;
      };
    });
  }
  {  // export
    struct A { std::string db, run, format = "csv"; };
    auto a = std::make_shared<A>();
    CLI::App* cmd = app.add_subcommand("export", "A run's spec and time series");
    cmd->add_option("run", a->run, "Run key (or a unique prefix)")->required();
    cmd->add_option("--db", a->db, "Database file");
    cmd->add_option("--format", a->format, "csv or json");
    cmd->callback([=] {
      *run = [=] {
        CheckFormat(a->format, {"csv", "json"});
        store::Store s = OpenExisting(a->db);
        std::string key;
        try {
          key = store::Queries(s).ResolveKey(a->run);
        } catch (const store::QueryError& e) {
          throw UsageError(e.what());
        }
        const auto rows = store::Results(s).Samples(key);
        if (a->format == "csv") {
          WriteTimeSeriesCsv(std::cout, rows);
        } else {
          nlohmann::json j;
          j["key"] = key;
          j["status"] = *store::RunQueue(s).Status(key);
          j["spec"] = store::ParseStoredJson(*store::Queries(s).SpecJson(key),
                                             "run " + key + "'s spec_json");
          j["columns"] = TimeSeriesColumns();
          j["samples"] = nlohmann::json::array();
          for (const auto& r : rows) {
            nlohmann::json row = nlohmann::json::array();
            for (double x : r) row.push_back(std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x));
            j["samples"].push_back(row);
          }
          std::cout << j.dump() << "\n";
        }
        return kExitOk;
      };
    });
  }
  {  // sql
    struct A {
      std::string db, sql, format = "table";
      store::SqlLimits limits;
    };
    auto a = std::make_shared<A>();
    CLI::App* cmd = app.add_subcommand("sql", "One read-only SELECT on the database");
    cmd->add_option("sql", a->sql, "The SELECT statement")->required();
    cmd->add_option("--db", a->db, "Database file");
    cmd->add_option("--format", a->format, "table, csv or json");
    // CLI::Range lets NaN through (every comparison with it is false).
    cmd->add_option("--timeout", a->limits.timeout_s,
                    "Stop the statement after this many seconds (default 60)")
        ->check(CLI::Validator(
            [](std::string& text) {
              double s = 0;
              if (!CLI::detail::lexical_cast(text, s) || !(s >= 0.001 && s <= 1e6)) {
                return std::string("--timeout must be a number of seconds from 0.001 to 1e6");
              }
              return std::string();
            },
            "SECONDS in [0.001, 1e6]"));
    cmd->add_option("--max-rows", a->limits.max_rows,
                    "Refuse a result of more rows (default 1000000)")
        ->check(CLI::Range(int64_t{1}, int64_t{1} << 40));
    cmd->add_option("--max-bytes", a->limits.max_bytes,
                    "Refuse a result (or a value) of more bytes (default 268435456)")
        ->check(CLI::Range(int64_t{1024}, int64_t{1} << 40));
    cmd->callback([=] {
      *run = [=] {
        CheckFormat(a->format, {"table", "csv", "json"});
        const std::string path = DatabasePath(a->db);
        if (!std::filesystem::exists(path)) throw UsageError("no database at '" + path + "'");
        try {
          PrintTable(store::ReadOnlySql(path, a->sql, a->limits), a->format);
        } catch (const store::QueryError& e) {
          throw UsageError(e.what());
        }
        return kExitOk;
      };
    });
  }
  {  // merge
    struct A { std::string out; std::vector<std::string> in; };
    auto a = std::make_shared<A>();
    CLI::App* cmd = app.add_subcommand("merge", "Merge shard databases into OUT (idempotent)");
    cmd->add_option("out", a->out, "Output database")->required();
    cmd->add_option("inputs", a->in, "Input databases")->required();
    cmd->callback([=] {
      *run = [=] {
        for (const auto& p : a->in) {
          if (!std::filesystem::exists(p)) throw UsageError("no database at '" + p + "'");
        }
        try {
          const auto r = store::Merge(a->out, a->in);
          std::cout << "merged " << a->in.size() << " database(s) into " << a->out << ": "
                    << r.runs_copied << " runs copied, " << r.runs_unchanged << " unchanged, "
                    << r.runs_pending << " pending added, " << r.sweeps_added << " sweeps added\n";
        } catch (const store::MergeConflictError& e) {
          std::cerr << "jumpsweep: merge refused: " << e.what() << "\n";
          return kExitBadInput;
        }
        return kExitOk;
      };
    });
  }
}

}  // namespace jumpsweep::cli
