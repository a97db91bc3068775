#include "sph/physics/solid_boundary.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

template <int D>
void boundary_presented_velocity(const ParticleSetOf<D>& s,
                                 const neighbors::PairListOf<Vec<D>>& pairs,
                                 const std::vector<double>& rho, const std::vector<Vec<D>>& v,
                                 const std::vector<Vec<D>>& v_prescribed,
                                 std::vector<Vec<D>>& v_out) {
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
    if (!(fix_x && fix_y)) {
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
        if (!fix_x) vp.x = sum.x / w;
        if constexpr (D == 2) {
          if (!fix_y) vp.y = sum.y / w;
        } else {
          vp.y = sum.y / w;   // across the section: free unless every component is fixed
          if (!fix_y) vp.z = sum.z / w;
        }
      }
    }
    v_out[i] = vp;
  }
}

template void boundary_presented_velocity(const ParticleSetOf<2>&,
                                          const neighbors::PairListOf<Vec2>&,
                                          const std::vector<double>&, const std::vector<Vec2>&,
                                          const std::vector<Vec2>&, std::vector<Vec2>&);
template void boundary_presented_velocity(const ParticleSetOf<3>&,
                                          const neighbors::PairListOf<Vec3>&,
                                          const std::vector<double>&, const std::vector<Vec3>&,
                                          const std::vector<Vec3>&, std::vector<Vec3>&);

}  // namespace sph::physics
