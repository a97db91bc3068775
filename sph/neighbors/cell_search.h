#pragma once
// Linked-cell neighbour search (book 2.5.2.1), O(N) candidates per build. Cells are kept as a
// sorted list of occupied cells rather than a dense grid, so that a scene with a few particles
// spread over a huge area costs no more memory than a compact one.
#include <cstdint>
#include <vector>

#include "sph/core/vec.h"

namespace sph::neighbors {

// Compressed rows: the neighbours of particle i are index[offset[i] .. offset[i+1]).
struct NeighborRows {
  std::vector<int> offset;
  std::vector<int> index;
  int count(int i) const { return offset[i + 1] - offset[i]; }
};

// The work arrays of a search (cells, the particles in cell order, the fill cursors), kept by
// a caller that searches every few steps so that a rebuild allocates nothing once the sizes
// settle.
template <class V>
struct CellSearchWork {
  std::vector<int> cell, start, order, cursor;
  std::vector<int> low, high;   // per row: partners below / above its thread's block (serially: the pairs found)
  // In parallel, each thread's pairs of the first pass that its second pass writes, and where
  // each row's end in them.
  std::vector<std::vector<int>> kept;
  std::vector<int> kept_end;
  std::vector<V> xs;
  std::vector<char> flag_sorted, cell_flagged;   // with `skip`: the flags in cell order; cells all flagged
  // periodic_cell_search: the particles with their images, whose owner each is, their rows.
  std::vector<V> xa;
  std::vector<int> owner;
  NeighborRows all;
};

// All j != i with |x_i - x_j| < radius, by linked cells of side `radius` (of radius / 2 where
// that grid is compact); V is Vec2 or Vec3.
// With `skip` (one flag per particle), not the pairs of two flagged particles: a flagged
// particle does not scan the cells that hold flagged particles only (the wall layers of a
// scene, most of a 3D terrain).
template <class V>
void cell_search(const std::vector<V>& x, double radius, NeighborRows& out,
                 CellSearchWork<V>& work, const char* skip = nullptr);
template <class V>
void cell_search(const std::vector<V>& x, double radius, NeighborRows& out) {
  CellSearchWork<V> work;
  cell_search(x, radius, out, work);
}
// The same by testing every pair: the reference the tests compare against.
template <class V>
void brute_force_search(const std::vector<V>& x, double radius, NeighborRows& out);

}  // namespace sph::neighbors
