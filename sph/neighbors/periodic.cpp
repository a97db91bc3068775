#include "sph/neighbors/periodic.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sph::neighbors {

template <class V>
void periodic_cell_search(const std::vector<V>& x, double radius, const PeriodicX& period,
                          NeighborRows& out, CellSearchWork<V>& work) {
  if (!period.on()) {
    cell_search(x, radius, out, work);
    return;
  }
  if (period.length <= 2.0 * radius)
    throw std::invalid_argument("periodic search: the period " + std::to_string(period.length) +
                                " m must exceed twice the search radius " +
                                std::to_string(radius) + " m");
  const int n = static_cast<int>(x.size());
  // The particles, then their images across the nearer end.
  std::vector<V>& xa = work.xa;
  std::vector<int>& owner = work.owner;
  xa = x;
  owner.resize(n);
  for (int i = 0; i < n; ++i) owner[i] = i;
  const double lo = period.x0 + radius, hi = period.x0 + period.length - radius;
  for (int i = 0; i < n; ++i) {
    if (x[i].x < lo) {
      V im = x[i];
      im.x += period.length;
      xa.push_back(im);
      owner.push_back(i);
    } else if (x[i].x >= hi) {
      V im = x[i];
      im.x -= period.length;
      xa.push_back(im);
      owner.push_back(i);
    }
  }
  NeighborRows& all = work.all;
  cell_search(xa, radius, all, work);
  out.offset.assign(n + 1, 0);
  out.index.clear();
  for (int i = 0; i < n; ++i) {
    const std::size_t begin = out.index.size();
    for (int k = all.offset[i]; k < all.offset[i + 1]; ++k)
      if (owner[all.index[k]] != i) out.index.push_back(owner[all.index[k]]);
    std::sort(out.index.begin() + begin, out.index.end());
    out.offset[i + 1] = static_cast<int>(out.index.size());
  }
}

template void periodic_cell_search(const std::vector<Vec2>&, double, const PeriodicX&, NeighborRows&,
                                   CellSearchWork<Vec2>&);
template void periodic_cell_search(const std::vector<Vec3>&, double, const PeriodicX&, NeighborRows&,
                                   CellSearchWork<Vec3>&);

}  // namespace sph::neighbors
