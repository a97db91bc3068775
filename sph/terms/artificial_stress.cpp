#include "sph/terms/artificial_stress.h"

namespace sph::terms {

template <int D>
void ArtificialStressOf<D>::apply(RatesOf<D>& r) {
  physics::add_artificial_stress(as_, r.pairs, r.s.m, r.rho, r.s.stress, r.active, R_, r.acc);
}

template class ArtificialStressOf<2>;
template class ArtificialStressOf<3>;

}  // namespace sph::terms
