#include "sph/terms/density_diffusion.h"

#include "sph/physics/density_diffusion_molteni2009.h"

namespace sph::terms {

template <int D>
std::string DensityDiffusionOf<D>::describe() const {
  return "density diffusion delta " + term_number(delta_) +
         " (Molteni and Colagrossi 2009, hydrostatic part removed)";
}

template <int D>
void DensityDiffusionOf<D>::apply(RatesOf<D>& r) {
  const physics::DensityDiffusionOf<D> dd{delta_, fluid_.h, fluid_.eos.c0, fluid_.eos.rho0,
                                          fluid_.g};
  physics::add_density_diffusion(dd, r.s, r.pairs, r.s.rho, r.drho);
}

template class DensityDiffusionOf<2>;
template class DensityDiffusionOf<3>;

}  // namespace sph::terms
