#include "sph/physics/continuity_rate.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

void continuity_rate(const neighbors::PairList& pairs, const std::vector<double>& m,
                     const std::vector<Vec2>& v, std::vector<double>& drho_dt) {
  const int n = pairs.size();
  drho_dt.assign(n, 0.0);
#pragma omp parallel for schedule(static) if (n >= kParallelMinParticles)
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    for (int k = pairs.offset[i]; k < pairs.offset[i + 1]; ++k) {
      const int j = pairs.j[k];
      s += m[j] * dot(v[i] - v[j], pairs.gradW[k]);
    }
    drho_dt[i] = s;
  }
}

}  // namespace sph::physics
