#include "sph/terms/artificial_viscosity.h"

namespace sph::terms {

template <int D>
std::string ArtificialViscosityOf<D>::describe() const {
  if (av_.b == 0.0 && av_.k == 0.01)
    return "Monaghan artificial viscosity alpha " + term_number(av_.a) + " (2.60-2.64)";
  return "Monaghan artificial viscosity a " + term_number(av_.a) + " b " + term_number(av_.b) +
         " k " + term_number(av_.k) + " (2.60-2.64)";
}

template <int D>
void ArtificialViscosityOf<D>::apply(RatesOf<D>& r) {
  physics::add_monaghan_viscosity(av_, r.pairs, r.s.m, r.rho, r.v, r.c, r.active, r.acc);
}

template class ArtificialViscosityOf<2>;
template class ArtificialViscosityOf<3>;

}  // namespace sph::terms
