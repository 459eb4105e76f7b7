// The memory a process may still allocate, for the stages' estimates before large allocations.
#pragma once
#include <cstdint>

namespace vsph {

/// Memory free for this process: MemAvailable of /proc/meminfo, less where a cgroup limit or
/// an address-space limit (ulimit -v) leaves less; UINT64_MAX when none is known.
uint64_t available_memory_bytes();

}  // namespace vsph
