#include "sph/neighbors/verlet_list.h"

#include <algorithm>

#include "sph/neighbors/parallel_threshold.h"

namespace sph::neighbors {

template <class V>
bool VerletListOf<V>::update(const std::vector<V>& x, const std::vector<char>* skip, Skip mode) {
  bool rebuild = !built_ || x.size() != x_at_build_.size();
  if (!rebuild) {
    const double limit2 = 0.25 * skin_ * skin_;
    double worst = 0.0;
    const int n = static_cast<int>(x.size());
#pragma omp parallel for reduction(max : worst) schedule(static) if (run_parallel(n))
    for (int i = 0; i < n; ++i) worst = std::max(worst, norm2(period_.separation(x[i], x_at_build_[i])));
    rebuild = worst > limit2;
  }
  if (!rebuild) return false;
  const int n = static_cast<int>(x.size());
  idle_.assign(n, 0);
  const bool skipping = skip && !skip->empty();
  // Where most particles are skipped (the wall layers of a 3D scene, the idle walls of a
  // terrain), the search leaves their pairs out itself. Skip::Idle then searches twice: the
  // first search's flagged rows hold their unflagged candidates alone, so an empty one is
  // idle; the second leaves out the pairs of two idle particles. Elsewhere (and in a
  // periodic domain) the whole search and a filter cost less. Both give the same rows.
  const bool in_search = skipping && !period_.on() && skipped_share_ > 0.5;
  if (in_search) {
    const char* f = skip->data();
    cell_search(x, radius_ + skin_, rows_, work_, f);
    if (mode == Skip::Idle) {
      for (int i = 0; i < n; ++i) idle_[i] = f[i] && rows_.offset[i + 1] == rows_.offset[i];
      cell_search(x, radius_ + skin_, rows_, work_, idle_.data());
    }
  } else {
    periodic_cell_search(x, radius_ + skin_, period_, rows_, work_);
  }
  if (skipping && !in_search) {
    const char* f = skip->data();
    if (mode == Skip::Idle) {
      // The idle flags become the flags to skip: a flagged particle with an unflagged
      // candidate keeps every pair.
#pragma omp parallel for schedule(static) if (run_parallel(n))
      for (int i = 0; i < n; ++i) {
        if (!f[i]) continue;
        bool near = false;
        for (int k = rows_.offset[i]; k < rows_.offset[i + 1] && !near; ++k) near = !f[rows_.index[k]];
        idle_[i] = !near;
      }
      f = idle_.data();
    }
    // In place: each row keeps its candidates that are not both flagged, in their order.
    int w = 0;
    for (int i = 0; i < n; ++i) {
      const int begin = rows_.offset[i], end = rows_.offset[i + 1];
      rows_.offset[i] = w;
      for (int k = begin; k < end; ++k)
        if (!(f[i] && f[rows_.index[k]])) rows_.index[w++] = rows_.index[k];
    }
    rows_.offset[n] = w;
    rows_.index.resize(w);
  }
  if (skipping) {
    const char* f = mode == Skip::Idle ? idle_.data() : skip->data();
    long skipped = 0;
    for (int i = 0; i < n; ++i) skipped += f[i] != 0;
    skipped_share_ = n > 0 ? static_cast<double>(skipped) / n : 0.0;
  }
  x_at_build_ = x;
  built_ = true;
  ++builds_;
  return true;
}

template class VerletListOf<Vec2>;
template class VerletListOf<Vec3>;

}  // namespace sph::neighbors
