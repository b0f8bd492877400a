#include "engine/store/process.h"

#include <signal.h>

#include <cerrno>
#include <cstdint>
#include <fstream>
#include <sstream>

namespace jumpsweep::store {

namespace {

// State (field 3) and start time (field 22) of /proc/<pid>/stat; false if
// there is no such file. Field 2, the command in parentheses, may hold
// spaces and parentheses itself: the fields after it follow the last ')'.
bool ReadStat(int64_t pid, char* state, std::string* start_ticks) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!in || !std::getline(in, line)) return false;
  const size_t paren = line.rfind(')');
  if (paren == std::string::npos) return false;
  std::istringstream fields(line.substr(paren + 1));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i) {
    if (i == 3) *state = field.empty() ? '?' : field[0];
    if (i == 22) {
      *start_ticks = field;
      return true;
    }
  }
  return false;
}

std::string BootId() {
  static const std::string id = [] {
    std::ifstream in("/proc/sys/kernel/random/boot_id");
    std::string s;
    std::getline(in, s);
    return s;
  }();
  return id;
}

}  // namespace

std::string ProcessIdentity(int64_t pid) {
  if (pid <= 0) return "";
  char state = '?';
  std::string start;
  if (!ReadStat(pid, &state, &start) || state == 'Z' || state == 'X') return "";
  return start + "@" + BootId();
}

bool LocalProcessGone(int64_t pid, const std::string& identity) {
  if (pid <= 0 || pid > INT32_MAX) return false;  // not a pid we can judge
  if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return true;
  char state = '?';
  std::string start;
  // A process exists. Unreadable (no /proc, hidepid, it exited just now):
  // not known to be gone.
  if (!ReadStat(pid, &state, &start)) return false;
  if (state == 'Z' || state == 'X') return true;  // killed, not yet reaped
  return !identity.empty() && identity != start + "@" + BootId();
}

bool HolderGone(const std::string& local_host, const std::string& host, int64_t pid,
                const std::string& identity) {
  return !local_host.empty() && host == local_host && LocalProcessGone(pid, identity);
}

}  // namespace jumpsweep::store
