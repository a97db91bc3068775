#include "sph/analysis/surge_front.h"

#include <algorithm>

#include "sph/neighbors/cell_search.h"

namespace sph::analysis {

template <class V>
double surge_front(const std::vector<V>& pts, double dx, int min_neighbors) {
  neighbors::NeighborRows rows;
  neighbors::cell_search(pts, 1.5 * dx, rows);
  double front = -1e300;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i)
    if (rows.count(i) >= min_neighbors) front = std::max(front, pts[i].x + 0.5 * dx);
  return front;
}

template double surge_front(const std::vector<Vec2>&, double, int);
template double surge_front(const std::vector<Vec3>&, double, int);

double column_height(const std::vector<Vec2>& pts, double x_wall, double dx) {
  double top = 0.0;
  for (const Vec2& p : pts)
    if (p.x - x_wall < 1.5 * dx) top = std::max(top, p.y + 0.5 * dx);
  return top;
}

}  // namespace sph::analysis
