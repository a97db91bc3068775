#include "sph/terms/stress_divergence.h"

#include "sph/physics/stress_divergence.h"

namespace sph::terms {

template <int D>
void StressDivergenceOf<D>::apply(RatesOf<D>& r) {
  if (C_)
    physics::add_stress_divergence_corrected(r.pairs, r.s.m, r.rho, r.s.stress, *C_, r.active, P_,
                                             r.acc);
  else
    physics::add_stress_divergence(r.pairs, r.s.m, r.rho, r.s.stress, r.active, r.acc);
}

template class StressDivergenceOf<2>;
template class StressDivergenceOf<3>;

}  // namespace sph::terms
