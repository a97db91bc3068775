#include "sph/physics/continuity_rate.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

template <class V>
void continuity_rate(const neighbors::PairListOf<V>& pairs, const std::vector<double>& m,
                     const std::vector<V>& v, std::vector<double>& drho_dt) {
  const int n = pairs.size();
  drho_dt.assign(n, 0.0);
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    for (int k = pairs.offset[i]; k < pairs.offset[i + 1]; ++k) {
      const int j = pairs.j[k];
      s += m[j] * dot(v[i] - v[j], pairs.gradW[k]);
    }
    drho_dt[i] = s;
  }
}

template void continuity_rate(const neighbors::PairList&, const std::vector<double>&,
                              const std::vector<Vec2>&, std::vector<double>&);
template void continuity_rate(const neighbors::PairList3&, const std::vector<double>&,
                              const std::vector<Vec3>&, std::vector<double>&);

}  // namespace sph::physics
