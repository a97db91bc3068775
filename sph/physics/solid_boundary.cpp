#include "sph/physics/solid_boundary.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

template <int D>
void boundary_presented_velocity(const ParticleSetOf<D>& s,
                                 const neighbors::PairListOf<Vec<D>>& pairs,
                                 const std::vector<double>& rho, const std::vector<Vec<D>>& v,
                                 const std::vector<Vec<D>>& v_prescribed,
                                 std::vector<Vec<D>>& v_out, bool mirror) {
  using V = Vec<D>;
  const int n = s.size();
  v_out.resize(n);
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    if (!s.is_boundary(i)) {
      v_out[i] = v[i];
      continue;
    }
    V vp = v_prescribed[i];
    const int f = s.pnbf[i];
    const bool fix_x = f == kFixedX || f == kFixedXY, fix_y = f == kFixedY || f == kFixedXY;
    const bool fix_across = f == kFixedXY || f == kFixedAcross;   // 3D: the y component
    if (!(fix_x && fix_y) || mirror) {
      V sum;
      double w = 0.0;
      for (int k = pairs.offset[i]; k < pairs.offset[i + 1]; ++k) {
        const int j = pairs.j[k];
        if (s.is_boundary(j)) continue;
        const double vw = s.m[j] / rho[j] * pairs.W[k];
        sum = sum + v[j] * vw;
        w += vw;
      }
      if (w > 0.0) {
        V avg;
        for (int c = 0; c < D; ++c) avg[c] = sum[c] / w;
        // A fixed component: the prescribed value, or mirrored about it.
        const V fixed = mirror ? vp * 2.0 - avg : vp;
        vp.x = fix_x ? fixed.x : avg.x;
        if constexpr (D == 2) {
          vp.y = fix_y ? fixed.y : avg.y;
        } else {
          vp.y = fix_across ? fixed.y : avg.y;   // across the section
          vp.z = fix_y ? fixed.z : avg.z;
        }
      }
    }
    v_out[i] = vp;
  }
}

template void boundary_presented_velocity(const ParticleSetOf<2>&,
                                          const neighbors::PairListOf<Vec2>&,
                                          const std::vector<double>&, const std::vector<Vec2>&,
                                          const std::vector<Vec2>&, std::vector<Vec2>&, bool);
template void boundary_presented_velocity(const ParticleSetOf<3>&,
                                          const neighbors::PairListOf<Vec3>&,
                                          const std::vector<double>&, const std::vector<Vec3>&,
                                          const std::vector<Vec3>&, std::vector<Vec3>&, bool);

}  // namespace sph::physics
