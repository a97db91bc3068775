#include "sph/terms/artificial_viscosity.h"

namespace sph::terms {

template <int D>
void ArtificialViscosityOf<D>::apply(RatesOf<D>& r) {
  const std::size_t n = static_cast<std::size_t>(r.s.size());
  if (c_.size() != n || (n > 0 && c_[0] != fluid_.eos.c0)) c_.assign(n, fluid_.eos.c0);
  physics::add_monaghan_viscosity(av_, r.pairs, r.s.m, r.s.rho, r.s.v, c_, r.active, r.acc);
}

template class ArtificialViscosityOf<2>;
template class ArtificialViscosityOf<3>;

}  // namespace sph::terms
