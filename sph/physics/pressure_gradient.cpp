#include "sph/physics/pressure_gradient.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

template <int D>
void pressure_acceleration(const ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pl,
                           const std::vector<double>& rho, const std::vector<double>& p,
                           std::vector<Vec<D>>& acc, std::vector<Vec<D>>* gauge_force) {
  using V = Vec<D>;
  const int n = s.size();
  const int ngauge = gauge_force ? static_cast<int>(gauge_force->size()) : 0;
  std::vector<V> total(ngauge);
#pragma omp parallel if (run_parallel(n))
  {
    std::vector<V> gf(ngauge);
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
      if (s.is_boundary(i)) continue;
      const double pi = p[i] / (rho[i] * rho[i]);
      V a;
      for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
        const int j = pl.j[k];
        const V da = pl.gradW[k] * (-s.m[j] * (pi + p[j] / (rho[j] * rho[j])));
        a += da;
        if (ngauge && s.gauge[j] > 0) gf[s.gauge[j] - 1] -= da * s.m[i];
      }
      acc[i] = a;
    }
#pragma omp critical
    for (int g = 0; g < ngauge; ++g) total[g] += gf[g];
  }
  for (int g = 0; g < ngauge; ++g) (*gauge_force)[g] += total[g];
}

template void pressure_acceleration(const ParticleSetOf<2>&, const neighbors::PairListOf<Vec2>&,
                                    const std::vector<double>&, const std::vector<double>&,
                                    std::vector<Vec2>&, std::vector<Vec2>*);
template void pressure_acceleration(const ParticleSetOf<3>&, const neighbors::PairListOf<Vec3>&,
                                    const std::vector<double>&, const std::vector<double>&,
                                    std::vector<Vec3>&, std::vector<Vec3>*);

}  // namespace sph::physics
