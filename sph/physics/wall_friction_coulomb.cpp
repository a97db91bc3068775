#include "sph/physics/wall_friction_coulomb.h"

#include <algorithm>

namespace sph::physics {

template <int D>
void coulomb_wall_drag(const ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pl,
                       const std::vector<double>& rho, const std::vector<double>& p,
                       double tan_delta, WallDragOf<D>& drag) {
  using V = Vec<D>;
  const int n = s.size();
  drag.k.assign(n, 0.0);
  drag.v_wall.assign(n, V{});
  drag.gauge.assign(n, 0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (s.is_boundary(i)) continue;
    const double pi = p[i] / (rho[i] * rho[i]);
    V f_wall, normal, v_wall;
    double wsum = 0.0, rmin = 1e300;
    int nearest = -1;
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      const int j = pl.j[k];
      if (!s.is_boundary(j)) continue;
      f_wall += pl.gradW[k] * (-s.m[i] * s.m[j] * (pi + p[j] / (rho[j] * rho[j])));
      const double w = norm(pl.gradW[k]);
      normal += s.normal[j] * w;
      v_wall += s.v[j] * w;
      wsum += w;
      if (pl.r[k] < rmin) {
        rmin = pl.r[k];
        nearest = j;
      }
    }
    const double nn = norm(normal);
    if (!(wsum > 0) || !(nn > 0)) continue;
    const double N = dot(f_wall, normal * (1.0 / nn));
    if (!(N > 0)) continue;  // the wall does not push on i: no contact, no friction
    drag.v_wall[i] = v_wall * (1.0 / wsum);
    const double slip = norm(s.v[i] - drag.v_wall[i]);
    drag.k[i] = tan_delta * N / std::max(slip, kWallStickSpeed);
    drag.gauge[i] = s.gauge[nearest];
  }
}

template <int D>
void add_wall_drag_gauge_force(const WallDragOf<D>& drag, const std::vector<Vec<D>>& u,
                               std::vector<Vec<D>>& gauge_force) {
  for (std::size_t i = 0; i < drag.k.size(); ++i)
    if (drag.k[i] > 0 && drag.gauge[i] > 0)
      gauge_force[drag.gauge[i] - 1] += (u[i] - drag.v_wall[i]) * drag.k[i];
}

template void coulomb_wall_drag<2>(const ParticleSetOf<2>&, const neighbors::PairListOf<Vec2>&,
                                   const std::vector<double>&, const std::vector<double>&, double,
                                   WallDragOf<2>&);
template void coulomb_wall_drag<3>(const ParticleSetOf<3>&, const neighbors::PairListOf<Vec3>&,
                                   const std::vector<double>&, const std::vector<double>&, double,
                                   WallDragOf<3>&);
template void add_wall_drag_gauge_force<2>(const WallDragOf<2>&, const std::vector<Vec2>&,
                                           std::vector<Vec2>&);
template void add_wall_drag_gauge_force<3>(const WallDragOf<3>&, const std::vector<Vec3>&,
                                           std::vector<Vec3>&);

}  // namespace sph::physics
