#include "sph/terms/wall_pressure.h"

#include "sph/physics/wall_pressure_adami2012.h"

namespace sph::terms {

template <int D>
void WallPressureOf<D>::apply(RatesOf<D>& r) {
  physics::wall_pressure(r.s, r.pairs, fluid_.eos, fluid_.g, r.s.p, r.s.rho);
}

template class WallPressureOf<2>;
template class WallPressureOf<3>;

}  // namespace sph::terms
