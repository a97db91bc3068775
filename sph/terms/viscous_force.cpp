#include "sph/terms/viscous_force.h"

#include "sph/physics/viscosity_morris.h"

namespace sph::terms {

template <int D>
std::string ViscousForceOf<D>::describe() const {
  return std::string("viscosity: Newtonian (") + (central_ ? "central form, Monaghan 2005" : "Morris 1997") +
         ", no-slip walls 2.117-2.120" + (mirror_walls_ ? " at the material's viscosity" : "") + ")";
}

template <int D>
void ViscousForceOf<D>::apply(RatesOf<D>& r) {
  const std::size_t n = static_cast<std::size_t>(r.s.size());
  if (mu_.size() != n || (n > 0 && mu_[0] != fluid_.viscosity)) mu_.assign(n, fluid_.viscosity);
  physics::ViscosityInputOf<D> in{r.s, r.pairs, r.s.rho, mu_, fluid_.h, fluid_.dx, beta_max_};
  in.central = central_;
  in.mirror_wall_viscosity = mirror_walls_;
  physics::add_viscous_acceleration(in, r.acc, r.gauges);
}

template class ViscousForceOf<2>;
template class ViscousForceOf<3>;

}  // namespace sph::terms
