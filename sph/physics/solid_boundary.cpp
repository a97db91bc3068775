#include "sph/physics/solid_boundary.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

void boundary_presented_velocity(const ParticleSet& s, const neighbors::PairList& pairs,
                                 const std::vector<double>& rho, const std::vector<Vec2>& v,
                                 const std::vector<Vec2>& v_prescribed,
                                 std::vector<Vec2>& v_out) {
  const int n = s.size();
  v_out.resize(n);
#pragma omp parallel for schedule(static) if (n >= kParallelMinParticles)
  for (int i = 0; i < n; ++i) {
    if (!s.is_boundary(i)) {
      v_out[i] = v[i];
      continue;
    }
    Vec2 vp = v_prescribed[i];
    const int f = s.pnbf[i];
    const bool fix_x = f == kFixedX || f == kFixedXY, fix_y = f == kFixedY || f == kFixedXY;
    if (!(fix_x && fix_y)) {
      Vec2 sum;
      double w = 0.0;
      for (int k = pairs.offset[i]; k < pairs.offset[i + 1]; ++k) {
        const int j = pairs.j[k];
        if (s.is_boundary(j)) continue;
        const double vw = s.m[j] / rho[j] * pairs.W[k];
        sum = sum + v[j] * vw;
        w += vw;
      }
      if (w > 0.0) {
        if (!fix_x) vp.x = sum.x / w;
        if (!fix_y) vp.y = sum.y / w;
      }
    }
    v_out[i] = vp;
  }
}

}  // namespace sph::physics
