#include "sph/physics/xsph_monaghan1992.h"

namespace sph::physics {

template <int D>
void xsph_velocity(const ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pl,
                   const std::vector<double>& rho, const std::vector<Vec<D>>& v, double chi,
                   std::vector<Vec<D>>& v_hat) {
  const int n = s.size();
  v_hat.resize(n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    Vec<D> corr;
    if (!s.is_boundary(i)) {
      for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
        const int j = pl.j[k];
        if (s.is_boundary(j)) continue;
        corr += (v[j] - v[i]) * (s.m[j] / (0.5 * (rho[i] + rho[j])) * pl.W[k]);
      }
    }
    v_hat[i] = v[i] + corr * chi;
  }
}

template void xsph_velocity<2>(const ParticleSetOf<2>&, const neighbors::PairListOf<Vec2>&,
                               const std::vector<double>&, const std::vector<Vec2>&, double,
                               std::vector<Vec2>&);
template void xsph_velocity<3>(const ParticleSetOf<3>&, const neighbors::PairListOf<Vec3>&,
                               const std::vector<double>&, const std::vector<Vec3>&, double,
                               std::vector<Vec3>&);

}  // namespace sph::physics
