#pragma once
// Particle loops shorter than this run serially (an OpenMP `if` clause): below it the start-up
// and the barrier of a thread team cost more than the loop saves, above all on a machine
// shared with other jobs, where a waiting thread may not get a core for a while. Measured on
// two idle cores (docs/benchmarks.md): at 400 the elastic plate (664 particles) runs 1.43
// times faster on two threads than on one, the dam break at 1 cm (578) 10 % slower; at 2000
// neither gained.
#ifdef _OPENMP
#include <omp.h>
#endif

namespace sph {

constexpr int kParallelMinParticles = 400;

// True when a loop over n particles runs on one thread (short loop, or a single thread),
// so that a serial algorithm may replace the two-pass parallel one.
inline bool run_serial(int n) {
#ifdef _OPENMP
  return n < kParallelMinParticles || omp_get_max_threads() == 1;
#else
  (void)n;
  return true;
#endif
}
inline bool run_parallel(int n) { return !run_serial(n); }

// Loops of a few flops per particle (the vector updates of an iterative solve, many a step)
// pay for a team only on longer runs: the soil-water drag's CG at 1,818 particles (the
// embankment) took 6 % longer on two threads than on one with the threshold above.
constexpr int kParallelMinLight = 4000;
inline bool run_parallel_light(int n) { return n >= kParallelMinLight && run_parallel(n); }

}  // namespace sph
