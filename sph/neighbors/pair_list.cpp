#include "sph/neighbors/pair_list.h"

#include <stdexcept>
#include <string>
#include <variant>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "sph/neighbors/parallel_threshold.h"
#include "sph/neighbors/row_blocks.h"

namespace sph::neighbors {

namespace {

// Sizes a list for `total` pairs (capacity kept between builds).
template <class V>
void size_list(PairListOf<V>& out, std::size_t total) {
  out.j.resize(total);
  out.rij.resize(total);
  out.r.resize(total);
  out.W.resize(total);
  out.gradW.resize(total);
}

// One pair's values: d = x_i - x_j, r = |d|, W and grad_i W.
template <class V>
struct PairValues {
  V d, gw;
  double r, w;
};

// Writes one pair into slot p of a list (mirrored: as seen from j, exact under the swap).
template <class V>
inline void put(PairListOf<V>& out, int p, int j, const PairValues<V>& q, bool mirrored = false) {
  out.j[p] = j;
  out.rij[p] = mirrored ? -q.d : q.d;
  out.r[p] = q.r;
  out.W[p] = q.w;
  out.gradW[p] = mirrored ? -q.gw : q.gw;
}

// The values of the pair (x_i, x_j), false when it lies outside the support (s2 = support^2).
template <class V, class K>
inline bool pair_at(const K& kernel, const PeriodicX& per, double s2, const V& xi, const V& xj,
                    PairValues<V>& q) {
  q.d = per.separation(xi, xj);
  const double d2 = norm2(q.d);
  if (d2 >= s2) return false;
  q.r = std::sqrt(d2);
  double g;
  kernel.W_gradient(q.r, q.w, g);
  q.gw = q.r > 0.0 ? q.d * g : V{};
  return true;
}

// Serial: each pair is evaluated once, from the row of its lower index, and written to both
// rows (x_j - x_i = -(x_i - x_j) and the kernel values are exact under the swap, so the
// rows are the ones the parallel build gives). The candidate rows are symmetric and sorted
// (cell search by distance), so row i's partners above i are the end of its row; a first
// pass counts each pair into both rows of its list. Filling the rows in increasing i writes
// every row's partners below it (from the earlier rows, in increasing order) before its own
// partners above it: each row comes out sorted. `list(i, j)` picks the list of a pair (-1:
// none) and is symmetric.
template <class V, class K, class List>
void build_serial(const std::vector<V>& x, const NeighborRows& cand, const K& kernel,
                  double s2, const PeriodicX& per, List&& list, PairListOf<V>* const* outs,
                  int lists) {
  const int n = static_cast<int>(x.size());
  std::vector<int>& upper = outs[0]->upper_;
  upper.resize(n);
  for (int c = 0; c < lists; ++c) outs[c]->fill_.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    const int* first = cand.index.data() + cand.offset[i];
    const int* last = cand.index.data() + cand.offset[i + 1];
    const int* k = first;
    while (k < last && *k < i) ++k;
    upper[i] = static_cast<int>(k - cand.index.data());
    const V xi = x[i];
    for (; k < last; ++k)
      if (norm2(per.separation(xi, x[*k])) < s2) {
        const int c = list(i, *k);
        if (c < 0) continue;
        int* count = outs[c]->fill_.data() + 1;
        ++count[i];
        ++count[*k];
      }
  }
  for (int c = 0; c < lists; ++c) {
    PairListOf<V>& out = *outs[c];
    const int* count = out.fill_.data() + 1;
    out.offset[0] = 0;
    for (int i = 0; i < n; ++i) out.offset[i + 1] = out.offset[i] + count[i];
    size_list(out, static_cast<std::size_t>(out.offset[n]));
    for (int i = 0; i < n; ++i) out.fill_[i] = out.offset[i];
  }
  for (int i = 0; i < n; ++i) {
    const V xi = x[i];
    for (int k = upper[i]; k < cand.offset[i + 1]; ++k) {
      const int j = cand.index[k];
      const int c = list(i, j);
      PairValues<V> q;
      if (c < 0 || !pair_at(kernel, per, s2, xi, x[j], q)) continue;
      PairListOf<V>& out = *outs[c];
      put(out, out.fill_[i]++, j, q);
      put(out, out.fill_[j]++, i, q, true);
    }
  }
}

// In parallel, each thread owns a contiguous block [a, b) of rows (of equal numbers of
// candidates) and writes only those. A
// pair inside the block is evaluated once, from its lower row, and mirrored as in the serial
// build; a pair that crosses blocks is evaluated by both threads, each for its own row (the
// same values, exact under the swap). A first pass counts each row's pairs and those below
// the block, which lead the row; the second writes each row as [below the block][mirrored
// from the block, increasing][own pairs above, increasing]: sorted, and the serial build's
// lists bit for bit whatever the number of threads.
template <class V, class K, class List>
void build_parallel(const std::vector<V>& x, const NeighborRows& cand, const K& kernel,
                    double s2, const PeriodicX& per, List&& list, PairListOf<V>* const* outs,
                    int lists) {
  const int n = static_cast<int>(x.size());
  for (int c = 0; c < lists; ++c) outs[c]->fill_.resize(n + 1);
#pragma omp parallel
  {
    int a, b;
    thread_block(cand.offset, n, a, b);
    for (int i = a; i < b; ++i) {
      int count[kMaxPairLists] = {}, below[kMaxPairLists] = {};
      const V xi = x[i];
      for (int k = cand.offset[i]; k < cand.offset[i + 1]; ++k) {
        const int j = cand.index[k];
        if (norm2(per.separation(xi, x[j])) >= s2) continue;
        const int c = list(i, j);
        if (c < 0) continue;
        ++count[c];
        if (j < a) ++below[c];
      }
      for (int c = 0; c < lists; ++c) {
        outs[c]->offset[i + 1] = count[c];
        outs[c]->fill_[i] = below[c];
      }
    }
#pragma omp barrier
#pragma omp single
    for (int c = 0; c < lists; ++c) {
      PairListOf<V>& out = *outs[c];
      out.offset[0] = 0;
      for (int i = 0; i < n; ++i) out.offset[i + 1] += out.offset[i];
      size_list(out, static_cast<std::size_t>(out.offset[n]));
    }
    // (the implicit barrier of `single`)
    int lead[kMaxPairLists];
    for (int i = a; i < b; ++i)
      for (int c = 0; c < lists; ++c) outs[c]->fill_[i] += outs[c]->offset[i];
    for (int i = a; i < b; ++i) {
      const V xi = x[i];
      for (int c = 0; c < lists; ++c) lead[c] = outs[c]->offset[i];
      for (int k = cand.offset[i]; k < cand.offset[i + 1]; ++k) {
        const int j = cand.index[k];
        if (j >= a && j < i) continue;   // mirrored from row j
        const int c = list(i, j);
        PairValues<V> q;
        if (c < 0 || !pair_at(kernel, per, s2, xi, x[j], q)) continue;
        PairListOf<V>& out = *outs[c];
        if (j < a) {
          put(out, lead[c]++, j, q);
        } else {
          put(out, out.fill_[i]++, j, q);
          if (j < b) put(out, out.fill_[j]++, i, q, true);
        }
      }
    }
  }
}

template <class V, class K, class List>
void build(const std::vector<V>& x, const NeighborRows& cand, const K& kernel, const PeriodicX& per,
           List&& list, PairListOf<V>* const* outs, int lists) {
  const int n = static_cast<int>(x.size());
  const double support = kernel.support();
  const double s2 = support * support;
  for (int c = 0; c < lists; ++c) {
    outs[c]->offset.resize(n + 1);
    outs[c]->W0 = kernel.W(0.0);
  }
  if (run_serial(n)) build_serial(x, cand, kernel, s2, per, list, outs, lists);
  else build_parallel(x, cand, kernel, s2, per, list, outs, lists);
}

// The list of pair (i, j) from the groups of its particles.
struct ByGroup {
  const PairSplit& split;
  int operator()(int i, int j) const {
    return split.table[static_cast<std::size_t>((*split.group)[i]) * split.groups + (*split.group)[j]];
  }
};

template <class V, class Kernel>
void build_split(const std::vector<V>& x, const NeighborRows& candidates, const Kernel& kernel,
                 const PairSplit& split, PairListOf<V>* const* lists, int count,
                 const PeriodicX& period) {
  if (count < 1 || count > kMaxPairLists)
    throw std::invalid_argument("build_pairs: 1 to " + std::to_string(kMaxPairLists) + " lists");
  if (split.group->size() != x.size() ||
      split.table.size() != static_cast<std::size_t>(split.groups) * split.groups)
    throw std::invalid_argument("build_pairs: a group per particle and a groups x groups table");
  for (int a = 0; a < split.groups; ++a)
    for (int b = 0; b < split.groups; ++b)
      if (split.table[a * split.groups + b] != split.table[b * split.groups + a] ||
          split.table[a * split.groups + b] >= count)
        throw std::invalid_argument("build_pairs: the table of lists must be symmetric and name lists that exist");
  std::visit([&](const auto& k) { build(x, candidates, k, period, ByGroup{split}, lists, count); },
             kernel);
}
}  // namespace

void build_pairs(const std::vector<Vec2>& x, const NeighborRows& candidates,
                 const kernels::Kernel2& kernel, PairList& out, const PeriodicX& period) {
  PairList* outs[1] = {&out};
  std::visit([&](const auto& k) { build(x, candidates, k, period, [](int, int) { return 0; }, outs, 1); },
             kernel);
}

void build_pairs(const std::vector<Vec3>& x, const NeighborRows& candidates,
                 const kernels::Kernel3& kernel, PairList3& out, const PeriodicX& period) {
  PairList3* outs[1] = {&out};
  std::visit([&](const auto& k) { build(x, candidates, k, period, [](int, int) { return 0; }, outs, 1); },
             kernel);
}

void build_pairs(const std::vector<Vec2>& x, const NeighborRows& candidates,
                 const kernels::Kernel2& kernel, const PairSplit& split, PairList* const* lists,
                 int count, const PeriodicX& period) {
  build_split(x, candidates, kernel, split, lists, count, period);
}

void build_pairs(const std::vector<Vec3>& x, const NeighborRows& candidates,
                 const kernels::Kernel3& kernel, const PairSplit& split, PairList3* const* lists,
                 int count, const PeriodicX& period) {
  build_split(x, candidates, kernel, split, lists, count, period);
}

}  // namespace sph::neighbors
