#include "sph/physics/density_diffusion_molteni2009.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

template <int D>
void add_density_diffusion(const DensityDiffusionOf<D>& dd, const ParticleSetOf<D>& s,
                           const neighbors::PairListOf<Vec<D>>& pl, const std::vector<double>& rho,
                           std::vector<double>& drho_dt) {
  const int n = s.size();
  const double k = 2.0 * dd.delta * dd.h * dd.c0;
  const double hydro = dd.rho0 / (dd.c0 * dd.c0);
  const double eps = 0.01 * dd.h * dd.h;
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    if (s.is_boundary(i)) continue;
    double sum = 0.0;
    for (int q = pl.offset[i]; q < pl.offset[i + 1]; ++q) {
      const int j = pl.j[q];
      if (s.is_boundary(j)) continue;
      const Vec<D> xji = -pl.rij[q];
      const double dr = (rho[j] - rho[i]) - hydro * dot(dd.g, xji);
      sum += dr * dot(xji, pl.gradW[q]) / (pl.r[q] * pl.r[q] + eps) * s.m[j] / rho[j];
    }
    drho_dt[i] += k * sum;
  }
}

template void add_density_diffusion(const DensityDiffusionOf<2>&, const ParticleSetOf<2>&,
                                    const neighbors::PairListOf<Vec2>&, const std::vector<double>&,
                                    std::vector<double>&);
template void add_density_diffusion(const DensityDiffusionOf<3>&, const ParticleSetOf<3>&,
                                    const neighbors::PairListOf<Vec3>&, const std::vector<double>&,
                                    std::vector<double>&);

}  // namespace sph::physics
