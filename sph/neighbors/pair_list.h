#pragma once
// The interacting pairs of one configuration, with kernel values and gradients evaluated once
// so that every physics term reads them from contiguous arrays. Rows are full (i sees j and j
// sees i) so that per-particle loops need no atomics.
#include <vector>

#include "sph/core/vec.h"
#include "sph/kernels/kernels.h"
#include "sph/neighbors/cell_search.h"
#include "sph/neighbors/periodic.h"

namespace sph::neighbors {

template <class V>
struct PairListOf {
  std::vector<int> offset;     // size n + 1
  std::vector<int> j;          // neighbour index
  std::vector<V> rij;          // x_i - x_j
  std::vector<double> r;       // |x_i - x_j|
  std::vector<double> W;       // W(r_ij, h)
  std::vector<V> gradW;        // grad_i W_ij = dW/dr * (x_i - x_j) / r
  double W0 = 0.0;             // W(0, h), the self contribution to summations
  // The serial build's work arrays, kept so that rebuilding allocates nothing.
  std::vector<int> upper_, fill_;
  int size() const { return static_cast<int>(offset.size()) - 1; }
  long pairs() const { return static_cast<long>(j.size()); }
};

using PairList = PairListOf<Vec2>;
using PairList3 = PairListOf<Vec3>;

// The pairs of several particle groups (phases) split into lists: pair (i, j) goes to list
// table[group[i] * groups + group[j]], to none where that is -1 (the table symmetric).
struct PairSplit {
  const std::vector<char>* group = nullptr;   // one group per particle, 0 .. groups - 1
  int groups = 0;
  std::vector<int> table;                     // groups x groups list indices
};
constexpr int kMaxPairLists = 4;

// Keeps the candidates closer than the kernel support and evaluates the kernel on them; in a
// periodic domain rij is the separation of the nearest image.
void build_pairs(const std::vector<Vec2>& x, const NeighborRows& candidates,
                 const kernels::Kernel2& kernel, PairList& out, const PeriodicX& period = {});
void build_pairs(const std::vector<Vec3>& x, const NeighborRows& candidates,
                 const kernels::Kernel3& kernel, PairList3& out, const PeriodicX& period = {});
// The same into `count` lists (1 .. kMaxPairLists) by the split: each pair evaluated once,
// each list's rows full and sorted as build_pairs makes them.
void build_pairs(const std::vector<Vec2>& x, const NeighborRows& candidates,
                 const kernels::Kernel2& kernel, const PairSplit& split, PairList* const* lists,
                 int count, const PeriodicX& period = {});
void build_pairs(const std::vector<Vec3>& x, const NeighborRows& candidates,
                 const kernels::Kernel3& kernel, const PairSplit& split, PairList3* const* lists,
                 int count, const PeriodicX& period = {});

}  // namespace sph::neighbors
