#include "sph/physics/artificial_viscosity_monaghan.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

void add_monaghan_viscosity(const MonaghanViscosity& av, const neighbors::PairList& pairs,
                            const std::vector<double>& m, const std::vector<double>& rho,
                            const std::vector<Vec2>& v, const std::vector<double>& c,
                            const std::vector<char>& active, std::vector<Vec2>& acc) {
  const int n = pairs.size();
#pragma omp parallel for schedule(static) if (n >= kParallelMinParticles)
  for (int i = 0; i < n; ++i) {
    if (!active[i]) continue;
    Vec2 a;
    for (int k = pairs.offset[i]; k < pairs.offset[i + 1]; ++k) {
      const int j = pairs.j[k];
      const double pi =
          monaghan_pi(av, v[i] - v[j], pairs.rij[k], 0.5 * (c[i] + c[j]), 0.5 * (rho[i] + rho[j]));
      if (pi != 0.0) a = a - pairs.gradW[k] * (m[j] * pi);
    }
    acc[i] = acc[i] + a;
  }
}

}  // namespace sph::physics
