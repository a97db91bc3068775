#pragma once
// A domain periodic along x over [x0, x0 + length): a particle that leaves through one end
// comes back through the other, and a pair is taken at its nearest image (the minimum-image
// convention, valid while the length is more than twice the search radius). A periodic column
// carries a uniform flow with no inlet or outlet: the Darcy permeameter of the soil-water mode.
#include <cmath>
#include <vector>

#include "sph/core/vec.h"
#include "sph/neighbors/cell_search.h"

namespace sph::neighbors {

struct PeriodicX {
  double x0 = 0.0;
  double length = 0.0;  // 0: not periodic
  bool on() const { return length > 0.0; }
  // The x-separation of the nearest image.
  double image(double dx) const {
    if (!on()) return dx;
    if (dx > 0.5 * length) return dx - length;
    if (dx < -0.5 * length) return dx + length;
    return dx;
  }
  // x_i - x_j at the nearest image.
  template <class V>
  V separation(const V& xi, const V& xj) const {
    V d = xi - xj;
    d.x = image(d.x);
    return d;
  }
  // The position brought back into [x0, x0 + length).
  double wrap(double x) const {
    if (!on()) return x;
    const double t = std::floor((x - x0) / length);
    const double w = x - t * length;
    return (w >= x0 + length || w < x0) ? x0 : w;   // rounding at the ends
  }
};

// All j != i whose nearest image lies closer than `radius` (cell_search over the particles and
// their images within `radius` of either end); rows sorted by index. Needs length > 2 radius.
template <class V>
void periodic_cell_search(const std::vector<V>& x, double radius, const PeriodicX& period,
                          NeighborRows& out, CellSearchWork<V>& work);
template <class V>
void periodic_cell_search(const std::vector<V>& x, double radius, const PeriodicX& period,
                          NeighborRows& out) {
  CellSearchWork<V> work;
  periodic_cell_search(x, radius, period, out, work);
}

}  // namespace sph::neighbors
