#include "sph/run/health_check.h"

#include <vector>

#include "sph/neighbors/cell_search.h"

namespace sph::run {

Pairing particle_pairing(const ParticleSet& s, double dx) {
  std::vector<Vec2> x;
  x.reserve(s.size());
  for (int i = 0; i < s.size(); ++i)
    if (!s.is_boundary(i)) x.push_back(s.x[i]);
  neighbors::NeighborRows rows;
  neighbors::cell_search(x, 0.5 * dx, rows);
  Pairing p;
  p.material = static_cast<int>(x.size());
  Vec2 sum;
  for (int i = 0; i < p.material; ++i)
    if (rows.count(i) > 0) {
      ++p.paired;
      sum += x[i];
    }
  if (p.paired) p.centre = sum / static_cast<double>(p.paired);
  return p;
}

}  // namespace sph::run
