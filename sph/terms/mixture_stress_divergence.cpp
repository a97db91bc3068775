#include "sph/terms/mixture_stress_divergence.h"

#include "sph/physics/stress_divergence.h"

namespace sph::terms {

template <int D>
void MixtureStressDivergenceOf<D>::apply(MixtureOf<D>& mx) {
  physics::add_stress_divergence(mx.soil, mx.m_s, mx.rho_s, mx.s.stress, mx.soil_mask, mx.acc);
}

template <int D>
std::string PhaseArtificialViscosityOf<D>::describe() const {
  return phase_ == kWaterPhase
             ? "water: Monaghan artificial viscosity alpha " + term_number(av_.a) + " (2.60-2.64)"
             : "soil: Monaghan viscosity a " + term_number(av_.a) + " b " + term_number(av_.b) +
                   " (2.60-2.64), with the walls' presented velocity";
}

template <int D>
void PhaseArtificialViscosityOf<D>::apply(MixtureOf<D>& mx) {
  if (phase_ == kSoilPhase)
    physics::add_monaghan_viscosity(av_, mx.soil, mx.m_s, mx.rho_s, mx.v_seen, mx.c, mx.soil_mask, mx.acc);
  else
    physics::add_monaghan_viscosity(av_, mx.water, mx.s.m, mx.rho_w, mx.s.v, mx.c, mx.water_mask, mx.acc);
}

template class MixtureStressDivergenceOf<2>;
template class MixtureStressDivergenceOf<3>;
template class PhaseArtificialViscosityOf<2>;
template class PhaseArtificialViscosityOf<3>;

}  // namespace sph::terms
