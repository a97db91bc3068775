#include "sph/geometry/lattice_spacing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace sph::geometry {

std::vector<double> nearest_neighbour_distances(const std::vector<Vec2>& x) {
  const std::size_t n = x.size();
  if (n < 2) return std::vector<double>(n, std::numeric_limits<double>::infinity());
  Vec2 lo = x[0], hi = x[0];
  for (const Vec2& p : x) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
  if (!(extent > 0)) return std::vector<double>(n, std::numeric_limits<double>::infinity());
  // Cells of about one spacing of a uniform fill of the box; rings are searched outward until
  // no nearer neighbour can lie beyond the ring.
  const double area = std::max((hi.x - lo.x) * (hi.y - lo.y), extent * extent / n);
  const double cell = std::max(std::sqrt(area / n), extent * 1e-9);
  auto key = [&](long i, long j) { return (i << 32) ^ (j & 0xffffffffL); };
  auto index_of = [&](const Vec2& p) {
    return std::pair<long, long>{static_cast<long>(std::floor((p.x - lo.x) / cell)),
                                 static_cast<long>(std::floor((p.y - lo.y) / cell))};
  };
  std::unordered_map<long, std::vector<std::size_t>> cells;
  for (std::size_t k = 0; k < n; ++k) {
    const auto c = index_of(x[k]);
    cells[key(c.first, c.second)].push_back(k);
  }
  const long max_ring = static_cast<long>(extent / cell) + 2;
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  for (std::size_t k = 0; k < n; ++k) {
    const auto c = index_of(x[k]);
    double best2 = std::numeric_limits<double>::infinity();
    for (long ring = 0; ring <= max_ring; ++ring) {
      if (best2 < std::numeric_limits<double>::infinity() &&
          (ring - 1) * cell > std::sqrt(best2))
        break;
      for (long i = c.first - ring; i <= c.first + ring; ++i)
        for (long j = c.second - ring; j <= c.second + ring; ++j) {
          if (std::max(std::abs(i - c.first), std::abs(j - c.second)) != ring) continue;
          const auto it = cells.find(key(i, j));
          if (it == cells.end()) continue;
          for (std::size_t q : it->second) {
            if (q == k) continue;
            const double d2 = dot(x[q] - x[k], x[q] - x[k]);
            if (d2 > 0 && d2 < best2) best2 = d2;
          }
        }
    }
    nearest[k] = std::sqrt(best2);
  }
  return nearest;
}

SpacingEstimate lattice_spacing(const std::vector<Vec2>& x) {
  if (x.size() < 2) throw std::invalid_argument("a spacing needs at least two particles");
  const std::vector<double> nearest = nearest_neighbour_distances(x);
  const std::size_t n = x.size();
  std::vector<double> sorted;
  for (double d : nearest)
    if (std::isfinite(d)) sorted.push_back(d);
  if (sorted.empty()) throw std::invalid_argument("all particles lie at one point");
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  SpacingEstimate e;
  e.spacing = sorted[sorted.size() / 2];
  std::size_t off = 0;
  for (double d : nearest)
    if (!(std::abs(d - e.spacing) <= 0.1 * e.spacing)) ++off;
  e.off_lattice = static_cast<double>(off) / n;
  return e;
}

}  // namespace sph::geometry
