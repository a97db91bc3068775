#include "sph/physics/wall_stress_extrapolation.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

template <int D>
void extrapolate_wall_stress(ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pl,
                             const std::vector<double>& rho, Vec<D> g,
                             const std::vector<char>& extrapolate) {
  StressFields& st = s.stress;
  const bool mcc = !st.pc.empty();
  const int n = s.size();
  // Each wall particle reads only material stresses, so the walls are set in place.
#pragma omp parallel for schedule(static) if (n >= kParallelMinParticles)
  for (int w = 0; w < n; ++w) {
    if (!extrapolate[w]) continue;
    double sw = 0.0, xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0, pc = 0.0, e = 0.0;
    double xz = 0.0, yz = 0.0;
    for (int k = pl.offset[w]; k < pl.offset[w + 1]; ++k) {
      const int f = pl.j[k];
      if (s.is_boundary(f)) continue;
      const double a = s.m[f] / rho[f] * pl.W[k];
      const double head = rho[f] * dot(g, pl.rij[k]);  // rij = x_w - x_f
      sw += a;
      xx += a * (st.sxx[f] - head);
      yy += a * (st.syy[f] - head);
      zz += a * (st.szz[f] - head);
      xy += a * st.sxy[f];
      if constexpr (D == 3) {
        xz += a * st.sxz[f];
        yz += a * st.syz[f];
      }
      if (mcc) {
        pc += a * st.pc[f];
        e += a * st.void_ratio[f];
      }
    }
    if (sw > 0.0) {
      st.sxx[w] = xx / sw;
      st.syy[w] = yy / sw;
      st.szz[w] = zz / sw;
      st.sxy[w] = xy / sw;
      if constexpr (D == 3) {
        st.sxz[w] = xz / sw;
        st.syz[w] = yz / sw;
      }
      if (mcc) {
        st.pc[w] = pc / sw;
        st.void_ratio[w] = e / sw;
      }
    } else {
      st.sxx[w] = st.syy[w] = st.szz[w] = st.sxy[w] = 0.0;
      if constexpr (D == 3) st.sxz[w] = st.syz[w] = 0.0;
    }
  }
}

template void extrapolate_wall_stress(ParticleSetOf<2>&, const neighbors::PairListOf<Vec2>&,
                                      const std::vector<double>&, Vec2,
                                      const std::vector<char>&);
template void extrapolate_wall_stress(ParticleSetOf<3>&, const neighbors::PairListOf<Vec3>&,
                                      const std::vector<double>&, Vec3,
                                      const std::vector<char>&);

}  // namespace sph::physics
