// A preloaded counter of heap allocations (LD_PRELOAD=libmalloc_counter.so): every call of
// malloc, calloc and realloc in the process is counted, and the count is printed on stderr at
// exit as "mallocs N". tests/pipeline/test_allocations.sh runs a scene for two step counts
// and requires the difference to stay far below the number of extra steps: the time loop
// allocates nothing per step (only when a list outgrows its capacity).
#include <dlfcn.h>

#include <atomic>
#include <cstddef>
#include <cstdio>

namespace {
std::atomic<long> count{0};
using Malloc = void* (*)(std::size_t);
using Calloc = void* (*)(std::size_t, std::size_t);
using Realloc = void* (*)(void*, std::size_t);
Malloc real_malloc = nullptr;
Realloc real_realloc = nullptr;
Calloc real_calloc = nullptr;
// dlsym may itself call calloc before real_calloc is known: serve it from a static buffer.
alignas(16) char bootstrap[4096];
std::size_t bootstrap_used = 0;

struct Report {
  ~Report() { std::fprintf(stderr, "mallocs %ld\n", count.load()); }
} report;
}  // namespace

extern "C" void* malloc(std::size_t n) {
  if (!real_malloc) real_malloc = reinterpret_cast<Malloc>(dlsym(RTLD_NEXT, "malloc"));
  count.fetch_add(1, std::memory_order_relaxed);
  return real_malloc(n);
}

extern "C" void* realloc(void* p, std::size_t n) {
  if (!real_realloc) real_realloc = reinterpret_cast<Realloc>(dlsym(RTLD_NEXT, "realloc"));
  count.fetch_add(1, std::memory_order_relaxed);
  return real_realloc(p, n);
}

extern "C" void* calloc(std::size_t a, std::size_t b) {
  if (!real_calloc) {
    static bool resolving = false;
    if (resolving) {
      const std::size_t n = (a * b + 15) / 16 * 16;
      if (bootstrap_used + n > sizeof bootstrap) return nullptr;
      void* p = bootstrap + bootstrap_used;
      bootstrap_used += n;
      return p;   // zeroed: static storage
    }
    resolving = true;
    real_calloc = reinterpret_cast<Calloc>(dlsym(RTLD_NEXT, "calloc"));
    resolving = false;
  }
  count.fetch_add(1, std::memory_order_relaxed);
  return real_calloc(a, b);
}
