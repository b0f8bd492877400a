#include "engine/common/host.h"

#include <unistd.h>

namespace jumpsweep {

std::string HostName() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf;
}

}  // namespace jumpsweep
