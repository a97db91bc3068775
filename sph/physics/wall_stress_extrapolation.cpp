#include "sph/physics/wall_stress_extrapolation.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

void extrapolate_wall_stress(ParticleSet& s, const neighbors::PairList& pl,
                             const std::vector<double>& rho, Vec2 g,
                             const std::vector<char>& extrapolate) {
  StressFields& st = s.stress;
  const bool mcc = !st.pc.empty();
  const int n = s.size();
  // Each wall particle reads only material stresses, so the walls are set in place.
#pragma omp parallel for schedule(static) if (n >= kParallelMinParticles)
  for (int w = 0; w < n; ++w) {
    if (!extrapolate[w]) continue;
    double sw = 0.0, xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0, pc = 0.0, e = 0.0;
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
      if (mcc) {
        st.pc[w] = pc / sw;
        st.void_ratio[w] = e / sw;
      }
    } else {
      st.sxx[w] = st.syy[w] = st.szz[w] = st.sxy[w] = 0.0;
    }
  }
}

}  // namespace sph::physics
