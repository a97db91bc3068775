#include "sph/terms/pore_water_pressure.h"

#include "sph/physics/wall_pressure_adami2012.h"

namespace sph::terms {

template <int D>
std::string PoreWaterPressureOf<D>::describe() const {
  return "water: Tait (6.2) on rho / n, gamma " + term_number(eos_.gamma) + ", c0 " +
         term_number(eos_.c0) + " m/s; walls by Adami et al. 2012";
}

template <int D>
void PoreWaterPressureOf<D>::apply(MixtureOf<D>& mx) {
  ParticleSetOf<D>& s = mx.s;
  const int n = s.size();
  for (int i = 0; i < n; ++i)
    if (mx.phase[i] == kWaterPhase) s.p[i] = physics::tait_pressure(eos_, mx.rho_w[i]);
  physics::wall_pressure(s, mx.water, eos_, mx.g, s.p, mx.rho_w);
}

template class PoreWaterPressureOf<2>;
template class PoreWaterPressureOf<3>;

}  // namespace sph::terms
