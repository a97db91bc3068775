#include "sph/neighbors/periodic.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sph::neighbors {

template <class V>
void periodic_cell_search(const std::vector<V>& x, double radius, const PeriodicX& period,
                          NeighborRows& out) {
  if (!period.on()) {
    cell_search(x, radius, out);
    return;
  }
  if (period.length <= 2.0 * radius)
    throw std::invalid_argument("periodic search: the period " + std::to_string(period.length) +
                                " m must exceed twice the search radius " +
                                std::to_string(radius) + " m");
  const int n = static_cast<int>(x.size());
  // The particles, then their images across the nearer end.
  std::vector<V> xa(x);
  std::vector<int> owner(n);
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
  NeighborRows all;
  cell_search(xa, radius, all);
  out.offset.assign(n + 1, 0);
  out.index.clear();
  out.index.reserve(all.offset[n]);
  for (int i = 0; i < n; ++i) {
    const std::size_t begin = out.index.size();
    for (int k = all.offset[i]; k < all.offset[i + 1]; ++k)
      if (owner[all.index[k]] != i) out.index.push_back(owner[all.index[k]]);
    std::sort(out.index.begin() + begin, out.index.end());
    out.offset[i + 1] = static_cast<int>(out.index.size());
  }
}

template void periodic_cell_search(const std::vector<Vec2>&, double, const PeriodicX&, NeighborRows&);
template void periodic_cell_search(const std::vector<Vec3>&, double, const PeriodicX&, NeighborRows&);

}  // namespace sph::neighbors
