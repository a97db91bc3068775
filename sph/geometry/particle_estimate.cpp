#include "sph/geometry/particle_estimate.h"

#include <cmath>

namespace sph::geometry {

namespace {

double polyline_length(const std::vector<Vec2>& pts, bool closed) {
  double l = 0.0;
  for (std::size_t k = 1; k < pts.size(); ++k) l += norm(pts[k] - pts[k - 1]);
  if (closed && pts.size() > 2) l += norm(pts.front() - pts.back());
  return l;
}

}  // namespace

double estimate_particles(const Scene& sc) {
  const double dx = sc.params.spacing;
  if (!(dx > 0)) return 0.0;
  if (sc.has_terrain3) {
    const Terrain3Spec& t = sc.terrain3;
    if (!t.has_crop) return 0.0;
    const double area = std::abs((t.crop[2] - t.crop[0]) * (t.crop[3] - t.crop[1]));
    return area / (dx * dx) * (t.layers + 1);
  }
  double section = 0.0, area_box = 0.0;
  Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
  for (const MaterialSpec& m : sc.materials) section += std::abs(signed_area(m.contour)) / (dx * dx);
  int layers = 0;
  for (const WallSpec& w : sc.walls) {
    section += polyline_length(w.points, w.closed) * w.layers / dx;
    layers = std::max(layers, w.layers);
    for (const Vec2& p : w.points) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
  }
  if (sc.params.dimension != 3) return section;
  if (hi.x > lo.x) area_box = (hi.x - lo.x) * (hi.y - lo.y) / (dx * dx);
  return section * std::max(1.0, sc.width / dx) + (sc.side_walls ? 2.0 * layers * area_box : 0.0);
}

}  // namespace sph::geometry
