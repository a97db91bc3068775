#include "sph/physics/density_diffusion_molteni2009.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

void add_density_diffusion(const DensityDiffusion& dd, const ParticleSet& s,
                           const neighbors::PairList& pl, const std::vector<double>& rho,
                           std::vector<double>& drho_dt) {
  const int n = s.size();
  const double k = 2.0 * dd.delta * dd.h * dd.c0;
  const double hydro = dd.rho0 / (dd.c0 * dd.c0);
  const double eps = 0.01 * dd.h * dd.h;
#pragma omp parallel for schedule(static) if (n >= kParallelMinParticles)
  for (int i = 0; i < n; ++i) {
    if (s.is_boundary(i)) continue;
    double sum = 0.0;
    for (int q = pl.offset[i]; q < pl.offset[i + 1]; ++q) {
      const int j = pl.j[q];
      if (s.is_boundary(j)) continue;
      const Vec2 xji = -pl.rij[q];
      const double dr = (rho[j] - rho[i]) - hydro * dot(dd.g, xji);
      sum += dr * dot(xji, pl.gradW[q]) / (pl.r[q] * pl.r[q] + eps) * s.m[j] / rho[j];
    }
    drho_dt[i] += k * sum;
  }
}

}  // namespace sph::physics
