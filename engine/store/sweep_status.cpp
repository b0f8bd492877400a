// SweepStatuses: `jumpsweep status` (sweep_status.h).
#include "engine/store/sweep_status.h"

#include "engine/result/status.h"
#include "engine/store/process.h"
#include "engine/store/stored_input.h"
#include "engine/sweep/strict_json.h"

namespace jumpsweep::store {

std::vector<SweepStatus> SweepStatuses(const Store& store, const std::string& sweep,
                                       const std::string& local_host) {
  const Database& db = store.db();
  std::vector<SweepStatus> out;
  {
    Statement st(db, "SELECT name, title FROM sweeps WHERE ?1 = '' OR name = ?1 ORDER BY name");
    st.Bind(1, sweep);
    while (st.Step()) {
      SweepStatus s;
      s.name = st.ColumnText(0);
      s.title = st.ColumnText(1);
      out.push_back(s);
    }
  }
  if (!sweep.empty() && out.empty()) {
    throw QueryError("no sweep named '" + EchoKey(sweep) + "' in " + store.path());
  }
  if (sweep.empty()) {
    Statement orphans(db,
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
  Statement counts(db, "SELECT r.status, count(*), total(CASE WHEN " + finished +
                            " THEN r.wall_time_s END), "
                            "total(r.status = 'running' AND NOT (r.lease_expires_at > ?2))" +
                            in_sweep + " GROUP BY r.status");
  Statement failures(db, "SELECT substr(r.key, 1, 12), r.error" + in_sweep +
                              " AND r.status = 'failed' ORDER BY r.key");
  Statement workers(db, "SELECT coalesce(r.shard, ''), coalesce(r.host, ''), total(" + finished +
                             "), total(r.status = 'running'), total(CASE WHEN " + finished +
                             " THEN r.wall_time_s END)" + in_sweep +
                             " AND r.host IS NOT NULL GROUP BY 1, 2 ORDER BY 1, 2");
  Statement holders(db, "SELECT r.pid, r.pid_start" + in_sweep +
                             " AND r.status = 'running' AND r.host = ?2 ORDER BY r.pid");
  const double now = store.Now();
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
