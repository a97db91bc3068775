#include "sph/neighbors/cell_search.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "sph/neighbors/parallel_threshold.h"
#include "sph/neighbors/row_blocks.h"

namespace sph::neighbors {

namespace {

// Sorts one row. Rows are a few runs already in order (one per cell, filled in index order),
// which insertion sort handles in few moves; long rows (wide kernels) go to std::sort.
inline void sort_row(int* first, int* last) {
  if (last - first > 64) {
    std::sort(first, last);
    return;
  }
  for (int* a = first + 1; a < last; ++a) {
    const int v = *a;
    int* b = a;
    for (; b > first && b[-1] > v; --b) *b = b[-1];
    *b = v;
  }
}

// Fills rows from a visitor visit(i, s0, s1, emit) that emits the neighbours j of i other
// than those in [s0, s1), each row sorted by index.
// Serially each pair is found once, from its lower index: a first pass counts it into both
// rows; a second writes i into row j, so that every row's partners below it arrive in
// increasing order; the partners above then come from transposing those parts, again in
// increasing order. No row needs a sort, and `index` keeps its capacity between builds.
// The pairs of the first pass are kept for the second.
// In parallel each thread owns a block [a, b) of rows and writes only those: the pairs inside
// the block as serially (each found once, from its lower row, then transposed); a row's
// partners below and above the block, found from the row itself, lead and end it, each run
// sorted in place (few: the rows are near each other in index order). `low` and `high` hold
// those counts. The first pass, which counts, keeps the pairs the second writes (those below
// the block and those above the row) in its thread's `kept`, so that no row is searched twice.
template <class Visit, class Work>
void fill_rows(int n, Visit&& visit, NeighborRows& out, Work& work) {
  std::vector<int>& cursor = work.cursor;
  std::vector<int>& low = work.low;
  std::vector<int>& high = work.high;
  if (run_serial(n)) {
    // The pairs found (partners above each row, in the order found) are kept in `high`,
    // each row's end in `low`, so that the second pass reads them instead of searching again.
    out.offset.assign(n + 1, 0);
    int* count = out.offset.data() + 1;
    high.clear();
    low.resize(n);
    for (int i = 0; i < n; ++i) {
      visit(i, 0, i + 1, [&](int j) {
        ++count[i];
        ++count[j];
        high.push_back(j);
      });
      low[i] = static_cast<int>(high.size());
    }
    for (int i = 0; i < n; ++i) out.offset[i + 1] += out.offset[i];
    out.index.resize(out.offset[n]);
    int* index = out.index.data();
    cursor.assign(out.offset.begin(), out.offset.end() - 1);
    int* next = cursor.data();
    for (int i = 0, k = 0; i < n; ++i)
      for (; k < low[i]; ++k) index[next[high[k]]++] = i;
    for (int j = 0; j < n; ++j) {
      const int below_end = next[j];
      for (int k = out.offset[j]; k < below_end; ++k) index[next[index[k]]++] = j;
    }
    return;
  }
  cursor.resize(n);
  low.resize(n);
  high.resize(n);
  work.kept_end.resize(n);
#ifdef _OPENMP
  if (static_cast<int>(work.kept.size()) < omp_get_max_threads()) work.kept.resize(omp_get_max_threads());
#else
  if (work.kept.empty()) work.kept.resize(1);
#endif
  // Blocks of equal work from the rows of the last search (the caller's `out`, when it holds
  // one of this size): the rows of a wall layer or a sparse edge are shorter.
  if (out.offset.size() != static_cast<std::size_t>(n) + 1) out.offset.assign(n + 1, 0);
  const std::vector<int>& previous = out.offset;
#pragma omp parallel
  {
    int a, b;
    thread_block(previous, n, a, b);
#ifdef _OPENMP
    std::vector<int>& kept = work.kept[omp_get_thread_num()];
#else
    std::vector<int>& kept = work.kept[0];
#endif
    kept.clear();
    int* kept_end = work.kept_end.data();
#pragma omp barrier
    for (int i = a; i < b; ++i) {
      int c = 0, below = 0, above = 0;
      visit(i, 0, 0, [&](int j) {
        ++c;
        below += j < a;
        above += j >= b;
        if (j < a || j > i) kept.push_back(j);
      });
      out.offset[i + 1] = c;
      low[i] = below;
      high[i] = above;
      kept_end[i] = static_cast<int>(kept.size());
    }
#pragma omp barrier
#pragma omp single
    {
      out.offset[0] = 0;
      for (int i = 0; i < n; ++i) out.offset[i + 1] += out.offset[i];
      out.index.resize(out.offset[n]);
    }
    int* index = out.index.data();
    int* next = cursor.data();
    for (int i = a; i < b; ++i) next[i] = out.offset[i] + low[i];
    for (int i = a, k = 0; i < b; ++i) {
      int* lead = index + out.offset[i];
      int* tail = index + out.offset[i + 1] - high[i];
      int* const tail0 = tail;
      for (; k < kept_end[i]; ++k) {
        const int j = kept[k];
        if (j < a) *lead++ = j;
        else if (j >= b) *tail++ = j;
        else index[next[j]++] = i;
      }
      sort_row(index + out.offset[i], lead);
      sort_row(tail0, tail);
    }
    for (int j = a; j < b; ++j) {
      const int below_end = next[j];
      for (int k = out.offset[j] + low[j]; k < below_end; ++k) index[next[index[k]]++] = j;
    }
  }
}

}  // namespace

template <class V>
void cell_search(const std::vector<V>& x, double radius, NeighborRows& out,
                 CellSearchWork<V>& work, const char* skip) {
  constexpr int D = V::kDim;
  const int n = static_cast<int>(x.size());
  if (n == 0) {
    out.offset.assign(1, 0);
    out.index.clear();
    return;
  }

  double lo[D], hi[D];
  for (int d = 0; d < D; ++d) lo[d] = hi[d] = x[0][d];
  for (const V& p : x)
    for (int d = 0; d < D; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  const double inv = 1.0 / radius;
  const double r2 = radius * radius;
  double nc_d[D], cells_d = 1.0;
  for (int d = 0; d < D; ++d) {
    nc_d[d] = std::floor((hi[d] - lo[d]) * inv) + 1.0;
    cells_d *= nc_d[d];
  }

  const double compact = std::max(4.0 * n, 4096.0);
  if (cells_d <= compact) {
    // Compact scene: a dense grid of cells filled by a counting sort, O(N). Cell c of
    // coordinates (c_0, .., c_{D-1}) is c_0 + nc_0 (c_1 + nc_1 c_2): a run of cells along x is
    // contiguous, so each row of the (2 reach + 1)^(D-1) neighbour rows is one range of `order`.
    // Cells of half the radius where their grid is still compact: the 5^D cells around a
    // particle's cell cover (2.5 r)^D against the (3 r)^D of 3^D cells of side r, so that 30 %
    // (2D) and 42 % (3D) fewer candidates are tested for the same rows.
    double half_d = 1.0;
    for (int d = 0; d < D; ++d) half_d *= std::floor((hi[d] - lo[d]) * 2.0 * inv) + 1.0;
    const int reach = half_d <= compact ? 2 : 1;   // cells of side radius / reach
    const double cinv = reach * inv;
    int nc[D];
    for (int d = 0; d < D; ++d)
      nc[d] = static_cast<int>(std::floor((hi[d] - lo[d]) * cinv) + 1.0);
    std::size_t ncells = 1;
    for (int d = 0; d < D; ++d) ncells *= static_cast<std::size_t>(nc[d]);
    std::vector<int>& cell = work.cell;
    std::vector<int>& start = work.start;
    std::vector<int>& order = work.order;
    cell.resize(n);
    start.assign(ncells + 1, 0);
    order.resize(n);
    for (int i = 0; i < n; ++i) {
      int c = 0;
      for (int d = D - 1; d >= 0; --d)
        c = c * nc[d] + std::min(nc[d] - 1, static_cast<int>((x[i][d] - lo[d]) * cinv));
      cell[i] = c;
      ++start[cell[i] + 1];
    }
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    {
      std::vector<int>& fill = work.cursor;
      fill.assign(start.begin(), start.end() - 1);
      for (int i = 0; i < n; ++i) order[fill[cell[i]]++] = i;
    }
    // Positions in cell order, so that the scan of a cell reads contiguous memory.
    std::vector<V>& xs = work.xs;
    xs.resize(n);
    for (int k = 0; k < n; ++k) xs[k] = x[order[k]];
    const char* fs = nullptr;
    const char* cf = nullptr;
    if (skip) {
      work.flag_sorted.resize(n);
      work.cell_flagged.assign(ncells, 1);
      for (int k = 0; k < n; ++k) work.flag_sorted[k] = skip[order[k]];
      for (int i = 0; i < n; ++i)
        if (!skip[i]) work.cell_flagged[cell[i]] = 0;
      fs = work.flag_sorted.data();
      cf = work.cell_flagged.data();
    }
    // Calls row(c0, c1) for the x-ranges [c0, c1] of cells next to the cell of particle i.
    auto rows_of = [&](int i, auto&& row) {
      const int cx = cell[i] % nc[0];
      const int rest = cell[i] / nc[0];
      const int x0 = std::max(0, cx - reach), x1 = std::min(nc[0] - 1, cx + reach);
      if constexpr (D == 2) {
        const int cy = rest;
        for (int yy = std::max(0, cy - reach); yy <= std::min(nc[1] - 1, cy + reach); ++yy)
          row(yy * nc[0] + x0, yy * nc[0] + x1);
      } else {
        const int cy = rest % nc[1], cz = rest / nc[1];
        for (int zz = std::max(0, cz - reach); zz <= std::min(nc[2] - 1, cz + reach); ++zz)
          for (int yy = std::max(0, cy - reach); yy <= std::min(nc[1] - 1, cy + reach); ++yy) {
            const int base = (zz * nc[1] + yy) * nc[0];
            row(base + x0, base + x1);
          }
      }
    };
    auto visit = [&](int i, int s0, int s1, auto&& emit) {
      const V xi = x[i];
      if (fs && skip[i]) {
        // A flagged particle: only the unflagged ones, cell by cell.
        rows_of(i, [&](int c0, int c1) {
          for (int c = c0; c <= c1; ++c) {
            if (cf[c]) continue;
            for (int k = start[c]; k < start[c + 1]; ++k) {
              const int j = order[k];
              if (!fs[k] && (j < s0 || j >= s1) && norm2(xi - xs[k]) < r2) emit(j);
            }
          }
        });
        return;
      }
      rows_of(i, [&](int c0, int c1) {
        for (int k = start[c0]; k < start[c1 + 1]; ++k) {
          const int j = order[k];
          if ((j < s0 || j >= s1) && j != i && norm2(xi - xs[k]) < r2) emit(j);
        }
      });
    };
    fill_rows(n, visit, out, work);
    return;
  }

  // Sparse scene (a few particles over a huge area): a sorted list of occupied cells, so
  // memory follows the particles rather than the domain. Keys pack the cell coordinates,
  // 31 bits each in 2D, 21 in 3D.
  constexpr int bits = D == 2 ? 31 : 21;
  constexpr std::int64_t row = std::int64_t(1) << bits;
  for (int d = 0; d < D; ++d)
    if (nc_d[d] + 2 >= double(row))
      throw std::length_error("cell search: the particles span more than 2^" +
                              std::to_string(bits) + " cells of the kernel support along an axis");
  std::vector<std::int64_t> cc(static_cast<std::size_t>(n) * D), key(n);
  auto pack = [&](const std::int64_t* c) {
    std::int64_t k = 0;
    for (int d = D - 1; d >= 0; --d) k = k * row + c[d];
    return k;
  };
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d)
      cc[std::size_t(i) * D + d] = static_cast<std::int64_t>(std::floor((x[i][d] - lo[d]) * inv)) + 1;
    key[i] = pack(&cc[std::size_t(i) * D]);
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return key[a] != key[b] ? key[a] < key[b] : a < b;
  });
  std::vector<std::int64_t> sorted_key(n);
  for (int k = 0; k < n; ++k) sorted_key[k] = key[order[k]];
  auto scan = [&](int i, int s0, int s1, const std::int64_t* c, auto&& emit) {
    // The x-range of cells c - 1 .. c + 1 along x at the other coordinates of c.
    std::int64_t a[D], b[D];
    for (int d = 0; d < D; ++d) a[d] = b[d] = c[d];
    a[0] -= 1;
    b[0] += 1;
    const std::int64_t lo_key = pack(a), hi_key = pack(b);
    auto first = std::lower_bound(sorted_key.begin(), sorted_key.end(), lo_key);
    for (auto it = first; it != sorted_key.end() && *it <= hi_key; ++it) {
      const int j = order[it - sorted_key.begin()];
      if (j == i || (j >= s0 && j < s1) || (skip && skip[i] && skip[j])) continue;
      if (norm2(x[i] - x[j]) < r2) emit(j);
    }
  };
  auto visit = [&](int i, int s0, int s1, auto&& emit) {
    const std::int64_t* ci = &cc[std::size_t(i) * D];
    std::int64_t c[D];
    for (int d = 0; d < D; ++d) c[d] = ci[d];
    if constexpr (D == 2) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        c[1] = ci[1] + dy;
        scan(i, s0, s1, c, emit);
      }
    } else {
      for (std::int64_t dz = -1; dz <= 1; ++dz)
        for (std::int64_t dy = -1; dy <= 1; ++dy) {
          c[1] = ci[1] + dy;
          c[2] = ci[2] + dz;
          scan(i, s0, s1, c, emit);
        }
    }
  };
  fill_rows(n, visit, out, work);
}

template void cell_search(const std::vector<Vec2>& x, double radius, NeighborRows& out,
                          CellSearchWork<Vec2>& work, const char* skip);
template void cell_search(const std::vector<Vec3>& x, double radius, NeighborRows& out,
                          CellSearchWork<Vec3>& work, const char* skip);

template <class V>
void brute_force_search(const std::vector<V>& x, double radius, NeighborRows& out) {
  const int n = static_cast<int>(x.size());
  out.offset.assign(n + 1, 0);
  out.index.clear();
  const double r2 = radius * radius;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      if (j != i && norm2(x[i] - x[j]) < r2) out.index.push_back(j);
    out.offset[i + 1] = static_cast<int>(out.index.size());
  }
}

template void brute_force_search(const std::vector<Vec2>& x, double radius, NeighborRows& out);
template void brute_force_search(const std::vector<Vec3>& x, double radius, NeighborRows& out);

}  // namespace sph::neighbors
