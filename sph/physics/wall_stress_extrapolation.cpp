#include "sph/physics/wall_stress_extrapolation.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

template <int D>
void extrapolate_wall_stress(ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pl,
                             const std::vector<double>& rho, Vec<D> g,
                             const std::vector<char>& extrapolate, Vec<D> b) {
  StressFields& st = s.stress;
  const bool shear = norm2(b) > 0.0;
  const bool mcc = !st.pc.empty();
  const int n = s.size();
  // Each wall particle reads only material stresses, so the walls are set in place.
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int w = 0; w < n; ++w) {
    if (!extrapolate[w]) continue;
    double sw = 0.0, xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0, pc = 0.0, e = 0.0;
    double xz = 0.0, yz = 0.0;
    // The tangential force b_t n^T + n b_t^T of the wall's normal (zero without a shear force).
    Vec<D> nw, bt;
    if (shear) {
      nw = s.normal[w];
      bt = b - nw * dot(b, nw);
    }
    for (int k = pl.offset[w]; k < pl.offset[w + 1]; ++k) {
      const int f = pl.j[k];
      if (s.is_boundary(f)) continue;
      const double a = s.m[f] / rho[f] * pl.W[k];
      const double head = rho[f] * dot(g, pl.rij[k]);  // rij = x_w - x_f
      sw += a;
      double txx = 0, tyy = 0, tzz = 0, txy = 0, txz = 0, tyz = 0;
      if (shear) {
        const double c = -rho[f] * dot(pl.rij[k], nw);
        txx = 2 * c * bt.x * nw.x;
        tyy = 2 * c * bt.y * nw.y;
        txy = c * (bt.x * nw.y + nw.x * bt.y);
        if constexpr (D == 3) {
          tzz = 2 * c * bt.z * nw.z;
          txz = c * (bt.x * nw.z + nw.x * bt.z);
          tyz = c * (bt.y * nw.z + nw.y * bt.z);
        }
      }
      xx += a * (st.sxx[f] - head + txx);
      yy += a * (st.syy[f] - head + tyy);
      zz += a * (st.szz[f] - head + tzz);
      xy += a * (st.sxy[f] + txy);
      if constexpr (D == 3) {
        xz += a * (st.sxz[f] + txz);
        yz += a * (st.syz[f] + tyz);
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
                                      const std::vector<char>&, Vec2);
template void extrapolate_wall_stress(ParticleSetOf<3>&, const neighbors::PairListOf<Vec3>&,
                                      const std::vector<double>&, Vec3,
                                      const std::vector<char>&, Vec3);

}  // namespace sph::physics
