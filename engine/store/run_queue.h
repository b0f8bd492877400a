// Sweeps and runs as a queue of work: registering them (as 'pending'),
// reading their status, and claiming them under leases, which make kill -9
// and several workers safe (docs/database.md).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/result/status.h"
#include "engine/store/store.h"

namespace jumpsweep::store {

// (run key, canonical spec JSON text) pairs, in sweep order.
using RunList = std::vector<std::pair<std::string, std::string>>;

// A run not finished (running or pending): who holds or last held it. For
// `run` to say why it ends with runs left.
struct Lease {
  std::string key, host;  // host "" when never claimed
  int64_t pid = 0;
  double expires_at = 0;     // unix s; NaN when none
  bool holder_gone = false;  // on local_host, and that process is gone
};

class RunQueue {
 public:
  explicit RunQueue(Store& store) : store_(store) {}

  // One transaction: upserts the sweep (title, path), inserts the runs it
  // lacks as 'pending' (existing runs are never touched) and upserts
  // membership with position = index in `runs`.
  void RegisterSweep(const std::string& name, const std::string& title, const std::string& path,
                     const RunList& runs);
  // Inserts the runs it lacks as 'pending', in no sweep (e.g. `optimize --db`).
  void AddRuns(const RunList& runs);

  // key -> status for the keys that exist.
  std::map<std::string, RunStatus> Statuses(const std::vector<std::string>& keys) const;
  // The run's status; nullopt when there is no such run.
  std::optional<RunStatus> Status(const std::string& key) const;

  // Atomically claims the first candidate that is 'pending', or 'running'
  // with an expired lease or held by a gone process of this host (its
  // worker died), or 'failed' if retry_failed: status 'running', host, pid
  // and its identity (process.h), lease_expires_at = now + lease_s (s),
  // attempts + 1, started_at = now. nullopt when none is claimable. `host`
  // must be this machine's name and `pid` a process on it: a lease of the
  // same host is judged by /proc.
  std::optional<std::string> ClaimRun(const std::vector<std::string>& candidates, bool retry_failed,
                                      const std::string& host, int64_t pid, double lease_s);
  // The same for up to n candidates in one transaction, in candidate order.
  std::vector<std::string> ClaimRuns(const std::vector<std::string>& candidates, int n,
                                     bool retry_failed, const std::string& host, int64_t pid,
                                     double lease_s);
  // Heartbeat: extends the leases still held by (host, pid) to now + lease_s.
  // Returns how many were renewed (fewer: a lease was lost to a reclaim).
  int RenewLeases(const std::vector<std::string>& keys, const std::string& host, int64_t pid,
                  double lease_s);
  // Returns running runs to 'pending' (Ctrl-C). Finished runs are untouched.
  void ReleaseRuns(const std::vector<std::string>& keys);
  // The keys' runs that are running or pending, with their (last) holders,
  // in the keys' order; holder_gone judged for local_host.
  std::vector<Lease> UnfinishedRuns(const std::vector<std::string>& keys,
                                    const std::string& local_host) const;

 private:
  Store& store_;
};

}  // namespace jumpsweep::store
