#include "sph/core/memory.h"

#include <fstream>
#include <sstream>
#include <string>

namespace sph {

std::uint64_t available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("MemAvailable:", 0) != 0) continue;
    std::istringstream is(line.substr(13));
    std::uint64_t kib = 0;
    if (is >> kib) return kib * 1024;
  }
  return 0;
}

}  // namespace sph
