#include "sph/terms/continuity.h"

#include "sph/physics/continuity_rate.h"

namespace sph::terms {

template <int D>
void ContinuityOf<D>::apply(RatesOf<D>& r) {
  physics::continuity_rate(r.pairs, r.s.m, r.v, r.drho);
}

template class ContinuityOf<2>;
template class ContinuityOf<3>;

}  // namespace sph::terms
