// RunQueue: registering sweeps and runs, their status, claims and leases.
#include "engine/store/run_queue.h"

#include "engine/store/process.h"
#include "engine/store/stored_input.h"

namespace jumpsweep::store {

namespace {

void InsertMissingRuns(Database& db, const RunList& runs) {
  Statement ins(db, "INSERT INTO runs (key, spec_json) VALUES (?, ?) ON CONFLICT (key) DO NOTHING");
  for (const auto& [key, spec] : runs) {
    ins.Reset();
    ins.Bind(1, key).Bind(2, spec).Run();
  }
}

}  // namespace

void RunQueue::RegisterSweep(const std::string& name, const std::string& title,
                             const std::string& path, const RunList& runs) {
  Database& db = store_.db();
  Transaction tx(db);
  Statement sweep(db,
                  "INSERT INTO sweeps (name, title, path, created_at) VALUES (?, ?, ?, ?) "
                  "ON CONFLICT (name) DO UPDATE SET title = excluded.title, path = excluded.path");
  sweep.Bind(1, name).Bind(2, title).Bind(3, path).Bind(4, store_.Now()).Run();
  InsertMissingRuns(db, runs);
  Statement member(db,
                   "INSERT INTO sweep_runs (sweep_name, run_key, position) VALUES (?, ?, ?) "
                   "ON CONFLICT (sweep_name, run_key) DO UPDATE SET position = excluded.position");
  for (size_t i = 0; i < runs.size(); ++i) {
    member.Reset();
    member.Bind(1, name).Bind(2, runs[i].first).Bind(3, static_cast<int64_t>(i)).Run();
  }
  tx.Commit();
}

void RunQueue::AddRuns(const RunList& runs) {
  Database& db = store_.db();
  Transaction tx(db);
  InsertMissingRuns(db, runs);
  tx.Commit();
}

std::map<std::string, RunStatus> RunQueue::Statuses(const std::vector<std::string>& keys) const {
  Database& db = store_.db();
  std::map<std::string, RunStatus> out;
  Statement st(db, "SELECT status FROM runs WHERE key = ?");
  for (const std::string& key : keys) {
    st.Reset();
    st.Bind(1, key);
    if (st.Step()) out[key] = StatusOf(st.ColumnText(0));
  }
  return out;
}

std::optional<RunStatus> RunQueue::Status(const std::string& key) const {
  auto m = Statuses({key});
  if (m.empty()) return std::nullopt;
  return m.begin()->second;
}

std::optional<std::string> RunQueue::ClaimRun(const std::vector<std::string>& candidates,
                                              bool retry_failed, const std::string& host,
                                              int64_t pid, double lease_s) {
  auto keys = ClaimRuns(candidates, 1, retry_failed, host, pid, lease_s);
  if (keys.empty()) return std::nullopt;
  return keys[0];
}

std::vector<std::string> RunQueue::ClaimRuns(const std::vector<std::string>& candidates, int n,
                                             bool retry_failed, const std::string& host,
                                             int64_t pid, double lease_s) {
  Database& db = store_.db();
  std::vector<std::string> claimed;
  if (n <= 0 || candidates.empty()) return claimed;
  const std::string identity = ProcessIdentity(pid);
  Transaction tx(db);
  const double now = store_.Now();  // after the lock: leases are judged at claim time
  Statement sel(db,
                "SELECT status, lease_expires_at, host, pid, pid_start FROM runs WHERE key = ?");
  Statement upd(
      db,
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

int RunQueue::RenewLeases(const std::vector<std::string>& keys, const std::string& host,
                          int64_t pid, double lease_s) {
  Database& db = store_.db();
  if (keys.empty()) return 0;
  Transaction tx(db);
  const double until = store_.Now() + lease_s;
  Statement upd(db,
                "UPDATE runs SET lease_expires_at = ? "
                "WHERE key = ? AND status = 'running' AND host IS ? AND pid IS ?");
  int renewed = 0;
  for (const std::string& key : keys) {
    upd.Reset();
    upd.Bind(1, until).Bind(2, key).Bind(3, host).Bind(4, pid).Run();
    renewed += db.Changes();
  }
  tx.Commit();
  return renewed;
}

void RunQueue::ReleaseRuns(const std::vector<std::string>& keys) {
  Database& db = store_.db();
  if (keys.empty()) return;
  Transaction tx(db);
  Statement upd(db,
                "UPDATE runs SET status = 'pending', lease_expires_at = NULL "
                "WHERE key = ? AND status = 'running'");
  for (const std::string& key : keys) {
    upd.Reset();
    upd.Bind(1, key).Run();
  }
  tx.Commit();
}

std::vector<Lease> RunQueue::UnfinishedRuns(const std::vector<std::string>& keys,
                                            const std::string& local_host) const {
  Database& db = store_.db();
  std::vector<Lease> out;
  Statement st(db,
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

}  // namespace jumpsweep::store
