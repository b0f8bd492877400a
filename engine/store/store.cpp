// Store: opening, sweeps and runs, claims and leases, status summaries.
#include "engine/store/store.h"

#include <chrono>
#include <thread>

#include "engine/store/integrity.h"
#include "engine/store/migrations.h"
#include "engine/store/process.h"
#include "engine/store/stored_input.h"
#include "engine/store/validation_store.h"
#include "engine/sweep/strict_json.h"

namespace jumpsweep::store {

RunStatus StatusOf(const std::string& text) {
  if (const std::optional<RunStatus> s = ParseRunStatus(text)) return *s;
  throw DbError("the database holds an unknown run status '" + text + "'");
}

bool HolderGone(const std::string& local_host, const std::string& host, int64_t pid,
                const std::string& identity) {
  return !local_host.empty() && host == local_host && LocalProcessGone(pid, identity);
}

namespace {

void InsertMissingRuns(Database& db, const RunList& runs) {
  Statement ins(db, "INSERT INTO runs (key, spec_json) VALUES (?, ?) ON CONFLICT (key) DO NOTHING");
  for (const auto& [key, spec] : runs) {
    ins.Reset();
    ins.Bind(1, key).Bind(2, spec).Run();
  }
}

int64_t TableCount(const Database& db) {
  Statement tables(db, "SELECT count(*) FROM sqlite_master");
  tables.Step();
  return tables.ColumnInt64(0);
}

}  // namespace

Store Store::Open(const std::string& path, bool read_only) {
  Database db(path, read_only);
  if (!read_only) {
    // Refuse a file that is not ours before changing anything in it (the
    // switch to WAL rewrites its header).
    const int version = SchemaVersion(db);
    CheckNotNewer(version);
    if (version == 0) {
      if (TableCount(db) > 0) {
        throw DbInputError(path +
                           " is not a jumpsweep database (it holds tables, and schema "
                           "version 0); nothing was written");
      }
    }
    // A database from elsewhere is input: its pages must be sound and it
    // must carry no trigger or view of its own before anything is written.
    CheckIntegrity(db);
    CheckOwnTriggersAndViews(db, version);
    db.EnableWal();
    Migrate(db);
    return Store(std::move(db));
  }
  int version = SchemaVersion(db);
  const int latest = LatestSchemaVersion();
  // A file with no tables yet may be a database another process is
  // creating (its schema lands in one transaction, within milliseconds):
  // wait for it a little before calling it foreign.
  for (int i = 0; version == 0 && i < 40 && TableCount(db) == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    db = Database(path, /*read_only=*/true);  // a fresh look (an immutable open caches)
    version = SchemaVersion(db);
  }
  CheckNotNewer(version);
  if (version == 0) {
    throw DbInputError(path + " is not a jumpsweep database (schema version 0" +
                       (TableCount(db) == 0 ? ", no tables" : "") + ")");
  }
  if (version < latest) {
    throw DbInputError("database schema version " + std::to_string(version) +
                       " is older than this jumpsweep's (" + std::to_string(latest) +
                       "); open it once with a writing command (e.g. jumpsweep run) to upgrade it");
  }
  return Store(std::move(db));
}

// ---- sweeps and runs ----

void Store::RegisterSweep(const std::string& name, const std::string& title,
                          const std::string& path, const RunList& runs) {
  Transaction tx(db_);
  Statement sweep(db_,
                  "INSERT INTO sweeps (name, title, path, created_at) VALUES (?, ?, ?, ?) "
                  "ON CONFLICT (name) DO UPDATE SET title = excluded.title, path = excluded.path");
  sweep.Bind(1, name).Bind(2, title).Bind(3, path).Bind(4, Now()).Run();
  InsertMissingRuns(db_, runs);
  Statement member(db_,
                   "INSERT INTO sweep_runs (sweep_name, run_key, position) VALUES (?, ?, ?) "
                   "ON CONFLICT (sweep_name, run_key) DO UPDATE SET position = excluded.position");
  for (size_t i = 0; i < runs.size(); ++i) {
    member.Reset();
    member.Bind(1, name).Bind(2, runs[i].first).Bind(3, static_cast<int64_t>(i)).Run();
  }
  tx.Commit();
}

void Store::AddRuns(const RunList& runs) {
  Transaction tx(db_);
  InsertMissingRuns(db_, runs);
  tx.Commit();
}

std::map<std::string, RunStatus> Store::Statuses(const std::vector<std::string>& keys) const {
  std::map<std::string, RunStatus> out;
  Statement st(db_, "SELECT status FROM runs WHERE key = ?");
  for (const std::string& key : keys) {
    st.Reset();
    st.Bind(1, key);
    if (st.Step()) out[key] = StatusOf(st.ColumnText(0));
  }
  return out;
}

std::optional<RunStatus> Store::Status(const std::string& key) const {
  auto m = Statuses({key});
  if (m.empty()) return std::nullopt;
  return m.begin()->second;
}

std::optional<std::string> Store::SpecJson(const std::string& key) const {
  Statement st(db_, "SELECT spec_json FROM runs WHERE key = ?");
  st.Bind(1, key);
  if (!st.Step()) return std::nullopt;
  return st.ColumnText(0);
}

std::string Store::ResolveKey(const std::string& prefix) const {
  return CheckedRunKey(ResolveKeyIn(db_, prefix));
}

std::vector<std::string> Store::SweepNames() const {
  std::vector<std::string> out;
  Statement st(db_, "SELECT name FROM sweeps ORDER BY name");
  while (st.Step()) out.push_back(st.ColumnText(0));
  return out;
}

std::vector<std::string> Store::SweepKeys(const std::string& sweep) const {
  std::vector<std::string> out = SweepKeysIn(db_, sweep);
  for (const std::string& k : out) CheckedRunKey(k);
  return out;
}

// ---- claiming ----

std::optional<std::string> Store::ClaimRun(const std::vector<std::string>& candidates,
                                           bool retry_failed, const std::string& host, int64_t pid,
                                           double lease_s) {
  auto keys = ClaimRuns(candidates, 1, retry_failed, host, pid, lease_s);
  if (keys.empty()) return std::nullopt;
  return keys[0];
}

std::vector<std::string> Store::ClaimRuns(const std::vector<std::string>& candidates, int n,
                                          bool retry_failed, const std::string& host, int64_t pid,
                                          double lease_s) {
  std::vector<std::string> claimed;
  if (n <= 0 || candidates.empty()) return claimed;
  const std::string identity = ProcessIdentity(pid);
  Transaction tx(db_);
  const double now = Now();  // after the lock: leases are judged at claim time
  Statement sel(db_,
                "SELECT status, lease_expires_at, host, pid, pid_start FROM runs WHERE key = ?");
  Statement upd(
      db_,
      "UPDATE runs SET status = 'running', host = ?, pid = ?, pid_start = ?, "
      "lease_expires_at = ?, attempts = attempts + 1, started_at = ?, finished_at = NULL, "
      "wall_time_s = NULL, error = NULL WHERE key = ?");
  for (const std::string& key : candidates) {
    sel.Reset();
    sel.Bind(1, key);
    if (!sel.Step()) continue;
    const RunStatus status = StatusOf(sel.ColumnText(0));
    const double lease = sel.ColumnDouble(1);  // NaN when NULL: counts as expired
    const bool claimable =
        status == RunStatus::kPending ||
        (status == RunStatus::kRunning &&
         (!(lease > now) ||
          HolderGone(host, sel.ColumnText(2), sel.ColumnInt64(3), sel.ColumnText(4)))) ||
        (status == RunStatus::kFailed && retry_failed);
    if (!claimable) continue;
    upd.Reset();
    upd.Bind(1, host).Bind(2, pid).BindTextOrNull(3, identity).Bind(4, now + lease_s).Bind(5, now);
    upd.Bind(6, key).Run();
    claimed.push_back(key);
    if (static_cast<int>(claimed.size()) >= n) break;
  }
  tx.Commit();
  return claimed;
}

int Store::RenewLeases(const std::vector<std::string>& keys, const std::string& host, int64_t pid,
                       double lease_s) {
  if (keys.empty()) return 0;
  Transaction tx(db_);
  const double until = Now() + lease_s;
  Statement upd(db_,
                "UPDATE runs SET lease_expires_at = ? "
                "WHERE key = ? AND status = 'running' AND host IS ? AND pid IS ?");
  int renewed = 0;
  for (const std::string& key : keys) {
    upd.Reset();
    upd.Bind(1, until).Bind(2, key).Bind(3, host).Bind(4, pid).Run();
    renewed += db_.Changes();
  }
  tx.Commit();
  return renewed;
}

void Store::ReleaseRuns(const std::vector<std::string>& keys) {
  if (keys.empty()) return;
  Transaction tx(db_);
  Statement upd(db_,
                "UPDATE runs SET status = 'pending', lease_expires_at = NULL "
                "WHERE key = ? AND status = 'running'");
  for (const std::string& key : keys) {
    upd.Reset();
    upd.Bind(1, key).Run();
  }
  tx.Commit();
}

std::vector<Lease> Store::UnfinishedRuns(const std::vector<std::string>& keys,
                                         const std::string& local_host) const {
  std::vector<Lease> out;
  Statement st(db_,
               "SELECT host, pid, pid_start, lease_expires_at FROM runs "
               "WHERE key = ? AND status IN ('running', 'pending')");
  for (const std::string& key : keys) {
    st.Reset();
    st.Bind(1, key);
    if (!st.Step()) continue;
    Lease l;
    l.key = key;
    l.host = st.ColumnText(0);
    l.pid = st.ColumnInt64(1);
    l.expires_at = st.ColumnDouble(3);
    l.holder_gone = HolderGone(local_host, l.host, l.pid, st.ColumnText(2));
    out.push_back(l);
  }
  return out;
}

// ---- status ----

std::vector<SweepStatus> Store::Summary(const std::string& sweep,
                                        const std::string& local_host) const {
  std::vector<SweepStatus> out;
  {
    Statement st(db_, "SELECT name, title FROM sweeps WHERE ?1 = '' OR name = ?1 ORDER BY name");
    st.Bind(1, sweep);
    while (st.Step()) {
      SweepStatus s;
      s.name = st.ColumnText(0);
      s.title = st.ColumnText(1);
      out.push_back(s);
    }
  }
  if (!sweep.empty() && out.empty()) {
    throw QueryError("no sweep named '" + EchoKey(sweep) + "' in " + path());
  }
  if (sweep.empty()) {
    Statement orphans(db_,
                      "SELECT 1 FROM runs AS r WHERE NOT EXISTS "
                      "(SELECT 1 FROM sweep_runs WHERE run_key = r.key) LIMIT 1");
    if (orphans.Step()) {
      SweepStatus s;
      s.title = "(runs in no sweep)";
      out.push_back(s);
    }
  }
  const std::string in_sweep =
      " FROM runs AS r WHERE ((?1 <> '' AND r.key IN "
      "(SELECT run_key FROM sweep_runs WHERE sweep_name = ?1)) OR (?1 = '' AND NOT EXISTS "
      "(SELECT 1 FROM sweep_runs WHERE run_key = r.key)))";
  const std::string finished = "r.status IN ('ok', 'infeasible', 'failed')";
  Statement counts(db_, "SELECT r.status, count(*), total(CASE WHEN " + finished +
                            " THEN r.wall_time_s END), "
                            "total(r.status = 'running' AND NOT (r.lease_expires_at > ?2))" +
                            in_sweep + " GROUP BY r.status");
  Statement failures(db_, "SELECT substr(r.key, 1, 12), r.error" + in_sweep +
                              " AND r.status = 'failed' ORDER BY r.key");
  Statement workers(db_, "SELECT coalesce(r.shard, ''), coalesce(r.host, ''), total(" + finished +
                             "), total(r.status = 'running'), total(CASE WHEN " + finished +
                             " THEN r.wall_time_s END)" + in_sweep +
                             " AND r.host IS NOT NULL GROUP BY 1, 2 ORDER BY 1, 2");
  Statement holders(db_, "SELECT r.pid, r.pid_start" + in_sweep +
                             " AND r.status = 'running' AND r.host = ?2 ORDER BY r.pid");
  const double now = Now();
  for (SweepStatus& s : out) {
    for (RunStatus status : kAllRunStatuses) s.counts[StatusName(status)] = 0;
    counts.Reset();
    counts.Bind(1, s.name).Bind(2, now);
    while (counts.Step()) {
      const int64_t n = counts.ColumnInt64(1);
      s.counts[counts.ColumnText(0)] = n;
      s.total += n;
      s.wall_time_s += counts.ColumnDouble(2);
      s.stale_running += static_cast<int64_t>(counts.ColumnDouble(3));
    }
    failures.Reset();
    failures.Bind(1, s.name);
    while (failures.Step()) s.failures.push_back({failures.ColumnText(0), failures.ColumnText(1)});
    if (!local_host.empty()) {
      holders.Reset();
      holders.Bind(1, s.name).Bind(2, local_host);
      while (holders.Step()) {
        const int64_t pid = holders.ColumnInt64(0);
        if (!LocalProcessGone(pid, holders.ColumnText(1))) continue;
        ++s.dead_local_running;
        if (s.dead_local_pids.empty() || s.dead_local_pids.back() != pid)
          s.dead_local_pids.push_back(pid);
      }
    }
    workers.Reset();
    workers.Bind(1, s.name);
    while (workers.Step()) {
      s.workers.push_back({workers.ColumnText(0), workers.ColumnText(1),
                           static_cast<int64_t>(workers.ColumnDouble(2)),
                           static_cast<int64_t>(workers.ColumnDouble(3)), workers.ColumnDouble(4)});
    }
  }
  return out;
}

}  // namespace jumpsweep::store
