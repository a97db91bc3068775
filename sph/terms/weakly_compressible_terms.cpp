#include "sph/terms/weakly_compressible_terms.h"

#include "sph/terms/artificial_viscosity.h"
#include "sph/terms/continuity.h"
#include "sph/terms/density_diffusion.h"
#include "sph/terms/pressure_force.h"
#include "sph/terms/tait_pressure.h"
#include "sph/terms/viscous_force.h"
#include "sph/terms/wall_pressure.h"

namespace sph::terms {

template <int D>
TermListOf<D> weakly_compressible_terms(const Parameters& p, const FluidOf<D>& fluid) {
  TermListOf<D> t;
  auto add = [&](auto term) { t.push_back(std::move(term)); };
  // The density rate: continuity sets it, the diffusion adds.
  add(std::make_unique<ContinuityOf<D>>());
  if (p.density_diffusion > 0) add(std::make_unique<DensityDiffusionOf<D>>(p.density_diffusion, fluid));
  // The state of the new density: the material's pressure, then the walls' from it.
  add(std::make_unique<TaitPressureOf<D>>(fluid, p.sound_speed <= 0));
  add(std::make_unique<WallPressureOf<D>>(fluid));
  // The forces: the pressure force sets the acceleration, the others add.
  add(std::make_unique<PressureForceOf<D>>());
  if (p.viscosity > 0)
    add(std::make_unique<ViscousForceOf<D>>(fluid, p.noslip_beta_max, p.viscous_form == "central",
                                            p.wall_viscosity == "material"));
  if (p.artificial_viscosity > 0)
    add(std::make_unique<ArtificialViscosityOf<D>>(
        physics::MonaghanViscosity{p.artificial_viscosity, 0.0, 0.01, fluid.h}));
  return t;
}

template TermListOf<2> weakly_compressible_terms<2>(const Parameters&, const FluidOf<2>&);
template TermListOf<3> weakly_compressible_terms<3>(const Parameters&, const FluidOf<3>&);

}  // namespace sph::terms
