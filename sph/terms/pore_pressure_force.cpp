#include "sph/terms/pore_pressure_force.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::terms {

template <int D>
void WaterPressureForceOf<D>::apply(MixtureOf<D>& mx) {
  const ParticleSetOf<D>& s = mx.s;
  const int n = s.size();
  const neighbors::PairListOf<Vec<D>>& pl = mx.water;
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    if (mx.phase[i] != kWaterPhase) continue;
    Vec<D> a;
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      const int j = pl.j[k];
      const double Vj = s.m[j] / (mx.phase[j] == kWallPhase ? mx.rho_w[j] : s.rho[j]);
      a -= pl.gradW[k] * (Vj * (s.p[i] + s.p[j]));
    }
    mx.acc[i] = a / mx.rho_w[i] + head_;
  }
}

template <int D>
void PorePressureForceOf<D>::apply(MixtureOf<D>& mx) {
  ParticleSetOf<D>& s = mx.s;
  const int n = s.size();
  // Each row reads the pressure of water and wall neighbours only, so a soil particle's pore
  // pressure can be written in place.
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    if (mx.phase[i] != kSoilPhase) continue;
    double sw = 0.0, sp = 0.0;
    auto each_water = [&](auto&& f) {
      for (int k = mx.cross.offset[i]; k < mx.cross.offset[i + 1]; ++k) f(mx.cross, k);
      for (int k = mx.soil.offset[i]; k < mx.soil.offset[i + 1]; ++k)
        if (mx.phase[mx.soil.j[k]] == kWallPhase) f(mx.soil, k);
    };
    each_water([&](const neighbors::PairListOf<Vec<D>>& pl, int k) {
      const int j = pl.j[k];
      const double Vj = s.m[j] / (mx.phase[j] == kWallPhase ? mx.rho_w[j] : s.rho[j]);
      sw += Vj * pl.W[k];
      sp += Vj * pl.W[k] * s.p[j];
    });
    const double pbar = sw > 0 ? sp / sw : 0.0;
    Vec<D> grad;
    each_water([&](const neighbors::PairListOf<Vec<D>>& pl, int k) {
      const int j = pl.j[k];
      const double Vj = s.m[j] / (mx.phase[j] == kWallPhase ? mx.rho_w[j] : s.rho[j]);
      grad += pl.gradW[k] * (Vj * (s.p[j] - pbar));
    });
    s.p[i] = pbar;
    mx.acc[i] = grad * (-1.0 / grain_density_) + head_;
  }
}

template class WaterPressureForceOf<2>;
template class WaterPressureForceOf<3>;
template class PorePressureForceOf<2>;
template class PorePressureForceOf<3>;

}  // namespace sph::terms
