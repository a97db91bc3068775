#include "sph/terms/mixture_density_diffusion.h"

#include "sph/physics/density_diffusion_molteni2009.h"

namespace sph::terms {

template <int D>
std::string MixtureDensityDiffusionOf<D>::describe() const {
  return "water: delta-SPH density diffusion " + term_number(delta_) + " (Molteni 2009)";
}

template <int D>
void MixtureDensityDiffusionOf<D>::apply(MixtureOf<D>& mx) {
  const int n = mx.s.size();
  const physics::DensityDiffusionOf<D> dd{delta_, h_, eos_.c0, rho0_, mx.g};
  diffusion_.assign(n, 0.0);
  physics::add_density_diffusion(dd, mx.s, mx.water, mx.rho_w, diffusion_);
  for (int i = 0; i < n; ++i)
    if (mx.phase[i] == kWaterPhase) mx.drho[i] += mx.nloc[i] * diffusion_[i];
}

template class MixtureDensityDiffusionOf<2>;
template class MixtureDensityDiffusionOf<3>;

}  // namespace sph::terms
