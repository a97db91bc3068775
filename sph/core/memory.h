#pragma once
// What the machine has: the memory the kernel reports available (MemAvailable of
// /proc/meminfo), for the size checks made before large allocations.
#include <cstdint>

namespace sph {

// Bytes of memory available to a new allocation; 0 when the system does not say.
std::uint64_t available_memory_bytes();

}  // namespace sph
