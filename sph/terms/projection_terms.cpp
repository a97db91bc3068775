#include "sph/terms/projection_terms.h"

#include <variant>

#include "sph/terms/free_surface_flags.h"
#include "sph/terms/particle_shifting.h"
#include "sph/terms/pressure_projection.h"
#include "sph/terms/projection_viscosity.h"
#include "sph/terms/wall_guard.h"
#include "sph/terms/xsph.h"

namespace sph::terms {

template <int D>
ProjectionTermListOf<D> projection_terms(const Parameters& p, const kernels::Kernel<D>& kernel,
                                         physics::ViscosityLawOf<D> law, std::string law_name) {
  ProjectionTermListOf<D> t;
  auto add = [&](auto term) { t.push_back(std::move(term)); };
  add(std::make_unique<ProjectionViscosityOf<D>>(p, std::move(law), std::move(law_name)));
  // The density criterion sets every particle's flag; the divergence one adds to it.
  add(std::make_unique<FreeSurfaceByDensityOf<D>>(p.density, p.free_surface_beta));
  const double divr = free_surface_divr_of(p);
  const double alone = free_surface_alone_of(p);
  if (divr > 0 || alone > 0)
    add(std::make_unique<FreeSurfaceByDivergenceOf<D>>(p.density, divr, alone));
  add(std::make_unique<PressureProjectionOf<D>>(p));
  if (p.xsph > 0) add(std::make_unique<XsphOf<D>>(p.xsph));
  if (p.shifting > 0) {
    const double w_dx = std::visit([&](const auto& k) { return k.W(p.spacing); }, kernel);
    add(std::make_unique<ParticleShiftingOf<D>>(p.shifting, p.smoothing_length, p.spacing, w_dx,
                                                   p.shift_velocity != 0));
  }
  add(std::make_unique<WallGuardOf<D>>(p.spacing));
  return t;
}

template ProjectionTermListOf<2> projection_terms<2>(const Parameters&, const kernels::Kernel<2>&,
                                                     physics::ViscosityLawOf<2>, std::string);
template ProjectionTermListOf<3> projection_terms<3>(const Parameters&, const kernels::Kernel<3>&,
                                                     physics::ViscosityLawOf<3>, std::string);

}  // namespace sph::terms
