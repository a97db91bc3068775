#include "sph/terms/mixture_continuity.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::terms {

template <int D>
std::string PhaseContinuityOf<D>::describe() const {
  return phase_ == kWaterPhase ? "water: continuity of the partial density n rho_w (2.55)"
                               : "soil: continuity of the partial density (1 - n) rho_s (2.55)";
}

template <int D>
void PhaseContinuityOf<D>::apply(MixtureOf<D>& mx) {
  const ParticleSetOf<D>& s = mx.s;
  const int n = s.size();
  const bool water = phase_ == kWaterPhase;
  const neighbors::PairListOf<Vec<D>>& pl = water ? mx.water : mx.soil;
  const std::vector<Vec<D>>& v = water ? s.v : mx.v_seen;
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    if (mx.phase[i] != phase_) continue;
    double sum = 0.0;
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      const int j = pl.j[k];
      const double Vj = water ? s.m[j] / (mx.phase[j] == kWallPhase ? mx.rho_w[j] : s.rho[j])
                              : mx.m_s[j] / mx.rho_s[j];
      sum += Vj * dot(v[i] - v[j], pl.gradW[k]);
    }
    mx.drho[i] = s.rho[i] * sum;
  }
}

template class PhaseContinuityOf<2>;
template class PhaseContinuityOf<3>;

}  // namespace sph::terms
