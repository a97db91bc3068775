#include "sph/physics/wall_pressure_adami2012.h"

#include <algorithm>

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

template <int D>
void wall_pressure(const ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pl,
                   const TaitEOS& eos, Vec<D> g, std::vector<double>& p, std::vector<double>& rho) {
  const int n = s.size();
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int w = 0; w < n; ++w) {
    if (!s.is_boundary(w)) continue;
    double sw = 0.0, sp = 0.0;
    for (int k = pl.offset[w]; k < pl.offset[w + 1]; ++k) {
      const int f = pl.j[k];
      if (s.is_boundary(f)) continue;
      sw += pl.W[k];
      sp += pl.W[k] * (p[f] + rho[f] * dot(g, pl.rij[k]));  // rij = x_w - x_f
    }
    p[w] = sw > 0.0 ? std::max(0.0, sp / sw) : 0.0;
    rho[w] = tait_density(eos, p[w]);
  }
}

template void wall_pressure(const ParticleSetOf<2>&, const neighbors::PairListOf<Vec2>&,
                            const TaitEOS&, Vec2, std::vector<double>&, std::vector<double>&);
template void wall_pressure(const ParticleSetOf<3>&, const neighbors::PairListOf<Vec3>&,
                            const TaitEOS&, Vec3, std::vector<double>&, std::vector<double>&);

}  // namespace sph::physics
