// Local processes as lease holders: a process's identity (its pid and
// start time) and whether the holder of a lease on this host is gone.
#pragma once

#include <cstdint>
#include <string>

namespace jumpsweep::store {

// "<starttime>@<boot id>" of a live process on this host (/proc/<pid>/stat
// field 22, clock ticks after boot; /proc/sys/kernel/random/boot_id), or ""
// when unknown (no such process, a zombie, no /proc).
std::string ProcessIdentity(int64_t pid);

// True when the process that took a lease on this host as (pid, identity)
// is certainly gone: no process has the pid, it is a zombie, or the process
// with the pid now is another one (a different identity: the pid was
// reused). identity "" (unknown) is judged by the pid alone.
bool LocalProcessGone(int64_t pid, const std::string& identity);

// True when a lease taken by (host, pid, identity) is held by a process of
// local_host (this machine) that is gone. "" local_host: never.
bool HolderGone(const std::string& local_host, const std::string& host, int64_t pid,
                const std::string& identity);

}  // namespace jumpsweep::store
