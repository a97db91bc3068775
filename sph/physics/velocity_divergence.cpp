#include "sph/physics/velocity_divergence.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

template <int D>
void velocity_divergence(const neighbors::PairListOf<Vec<D>>& pl, const std::vector<double>& m,
                         const std::vector<double>& rho, const std::vector<Vec<D>>& u,
                         std::vector<double>& div) {
  const int n = pl.size();
  div.resize(n);
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      const int j = pl.j[k];
      s += m[j] * dot(u[i] - u[j], pl.gradW[k]);
    }
    div[i] = -s / rho[i];
  }
}

template void velocity_divergence<2>(const neighbors::PairListOf<Vec2>&, const std::vector<double>&,
                                     const std::vector<double>&, const std::vector<Vec2>&,
                                     std::vector<double>&);
template void velocity_divergence<3>(const neighbors::PairListOf<Vec3>&, const std::vector<double>&,
                                     const std::vector<double>&, const std::vector<Vec3>&,
                                     std::vector<double>&);

}  // namespace sph::physics
