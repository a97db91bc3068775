#include "sph/physics/artificial_viscosity_monaghan.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

template <class V>
void add_monaghan_viscosity(const MonaghanViscosity& av, const neighbors::PairListOf<V>& pairs,
                            const std::vector<double>& m, const std::vector<double>& rho,
                            const std::vector<V>& v, const std::vector<double>& c,
                            const std::vector<char>& active, std::vector<V>& acc) {
  const int n = pairs.size();
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    if (!active[i]) continue;
    V a;
    for (int k = pairs.offset[i]; k < pairs.offset[i + 1]; ++k) {
      const int j = pairs.j[k];
      const double pi =
          monaghan_pi(av, v[i] - v[j], pairs.rij[k], 0.5 * (c[i] + c[j]), 0.5 * (rho[i] + rho[j]));
      if (pi != 0.0) a = a - pairs.gradW[k] * (m[j] * pi);
    }
    acc[i] = acc[i] + a;
  }
}

template void add_monaghan_viscosity(const MonaghanViscosity&, const neighbors::PairListOf<Vec2>&,
                                     const std::vector<double>&, const std::vector<double>&,
                                     const std::vector<Vec2>&, const std::vector<double>&,
                                     const std::vector<char>&, std::vector<Vec2>&);
template void add_monaghan_viscosity(const MonaghanViscosity&, const neighbors::PairListOf<Vec3>&,
                                     const std::vector<double>&, const std::vector<double>&,
                                     const std::vector<Vec3>&, const std::vector<double>&,
                                     const std::vector<char>&, std::vector<Vec3>&);

}  // namespace sph::physics
