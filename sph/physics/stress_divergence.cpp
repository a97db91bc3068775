#include "sph/physics/stress_divergence.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

void add_stress_divergence(const neighbors::PairList& pairs, const std::vector<double>& m,
                           const std::vector<double>& rho, const StressFields& st,
                           const std::vector<char>& active, std::vector<Vec2>& acc) {
  const int n = pairs.size();
#pragma omp parallel for schedule(static) if (n >= kParallelMinParticles)
  for (int i = 0; i < n; ++i) {
    if (!active[i]) continue;
    const double ri2 = 1.0 / (rho[i] * rho[i]);
    const double axx = st.sxx[i] * ri2, ayy = st.syy[i] * ri2, axy = st.sxy[i] * ri2;
    Vec2 a;
    for (int k = pairs.offset[i]; k < pairs.offset[i + 1]; ++k) {
      const int j = pairs.j[k];
      const double rj2 = 1.0 / (rho[j] * rho[j]);
      const double txx = axx + st.sxx[j] * rj2, tyy = ayy + st.syy[j] * rj2,
                   txy = axy + st.sxy[j] * rj2;
      const Vec2 g = pairs.gradW[k];
      a.x += m[j] * (txx * g.x + txy * g.y);
      a.y += m[j] * (txy * g.x + tyy * g.y);
    }
    acc[i] = acc[i] + a;
  }
}

}  // namespace sph::physics
