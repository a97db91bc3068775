#pragma once
// Contiguous blocks of rows of equal work for the threads of a team: block t of `blocks`
// starts at the first row whose running work reaches t / blocks of the total. `prefix` is a
// row-offset array (prefix[i] the work of rows 0 .. i-1, size n + 1); with none (empty, or of
// another size) the blocks hold equal numbers of rows.
#include <algorithm>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sph::neighbors {

inline int block_start(const std::vector<int>& prefix, int n, int t, int blocks) {
  if (t <= 0) return 0;
  if (t >= blocks) return n;
  if (static_cast<int>(prefix.size()) != n + 1 || prefix[n] <= 0)
    return static_cast<int>(static_cast<long>(n) * t / blocks);
  const long target = static_cast<long>(prefix[n]) * t / blocks;
  const auto it = std::lower_bound(prefix.begin(), prefix.begin() + n, target);
  return static_cast<int>(it - prefix.begin());
}

// The block [a, b) of the calling thread of a parallel region, by block_start.
inline void thread_block(const std::vector<int>& prefix, int n, int& a, int& b) {
#ifdef _OPENMP
  const int threads = omp_get_num_threads(), t = omp_get_thread_num();
#else
  const int threads = 1, t = 0;
#endif
  a = block_start(prefix, n, t, threads);
  b = block_start(prefix, n, t + 1, threads);
}

}  // namespace sph::neighbors
