#include "sph/physics/wall_penetration_guard.h"

#include <algorithm>

#include "sph/physics/wall_geometry.h"

namespace sph::physics {

template <int D>
int guard_wall_penetration(ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pl, double dx,
                           double min_gap) {
  const int n = s.size();
  int max_layer = 0;
  for (int i = 0; i < n; ++i)
    if (s.is_boundary(i)) max_layer = std::max(max_layer, s.layer[i]);
  const double deepest = -(max_layer + 1.0) * dx;
  int corrected = 0;
#pragma omp parallel for reduction(+ : corrected) schedule(static)
  for (int i = 0; i < n; ++i) {
    if (s.is_boundary(i)) continue;
    // The nearest first-layer wall particle defines the wall line seen by i.
    int w = -1;
    double best = 1e300;
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      const int j = pl.j[k];
      if (!s.is_boundary(j) || s.layer[j] != 0) continue;
      const double d2 = norm2(s.x[i] - s.x[j]);
      if (d2 < best) { best = d2; w = j; }
    }
    if (w < 0) continue;
    const double d = wall_distance(s, w, s.x[i], dx);
    if (d >= min_gap || d <= deepest) continue;
    const Vec<D> nrm = s.normal[w];
    s.x[i] += nrm * (min_gap - d);
    const double vn = dot(s.v[i] - s.v[w], nrm);
    if (vn < 0) s.v[i] -= nrm * vn;
    ++corrected;
  }
  return corrected;
}

template int guard_wall_penetration<2>(ParticleSetOf<2>&, const neighbors::PairListOf<Vec2>&,
                                       double, double);
template int guard_wall_penetration<3>(ParticleSetOf<3>&, const neighbors::PairListOf<Vec3>&,
                                       double, double);

}  // namespace sph::physics
