#include "valvesph/core/memory.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <fstream>
#include <string>

namespace vsph {

uint64_t available_memory_bytes() {
  uint64_t avail = UINT64_MAX;
  std::ifstream mem("/proc/meminfo");
  for (std::string key; mem >> key;) {
    uint64_t kb = 0;
    if (key == "MemAvailable:" && mem >> kb) avail = kb * 1024;
    mem.ignore(INT_MAX, '\n');
  }
  uint64_t limit = 0, used = 0;
  std::ifstream max("/sys/fs/cgroup/memory.max"), cur("/sys/fs/cgroup/memory.current");
  if (max >> limit && cur >> used && limit > used) avail = std::min(avail, limit - used);
  // An address-space limit (ulimit -v), less what the process maps already.
  rlimit as{};
  std::ifstream statm("/proc/self/statm");
  uint64_t pages = 0;
  if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY && statm >> pages) {
    const uint64_t mapped = pages * static_cast<uint64_t>(::sysconf(_SC_PAGESIZE));
    avail = std::min<uint64_t>(avail, as.rlim_cur > mapped ? as.rlim_cur - mapped : 0);
  }
  return avail;
}

}  // namespace vsph
