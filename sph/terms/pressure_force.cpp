#include "sph/terms/pressure_force.h"

#include "sph/physics/pressure_gradient.h"

namespace sph::terms {

template <int D>
void PressureForceOf<D>::apply(RatesOf<D>& r) {
  physics::pressure_acceleration(r.s, r.pairs, r.s.rho, r.s.p, r.acc, r.gauges);
}

template class PressureForceOf<2>;
template class PressureForceOf<3>;

}  // namespace sph::terms
