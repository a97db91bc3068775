#include "sph/terms/tait_pressure.h"

namespace sph::terms {

template <int D>
std::string TaitPressureOf<D>::describe() const {
  return "Tait equation of state (6.2), gamma " + term_number(fluid_.eos.gamma) + ", c0 " +
         term_number(fluid_.eos.c0) + " m/s" +
         (from_column_ ? " (10 sqrt(2 g H) of the column)" : "");
}

template <int D>
void TaitPressureOf<D>::apply(RatesOf<D>& r) {
  ParticleSetOf<D>& s = r.s;
  const int n = s.size();
  for (int i = 0; i < n; ++i)
    if (!s.is_boundary(i)) s.p[i] = physics::tait_pressure(fluid_.eos, s.rho[i]);
}

template class TaitPressureOf<2>;
template class TaitPressureOf<3>;

}  // namespace sph::terms
