#include "sph/terms/soil_water_terms.h"

#include "sph/terms/mixture_continuity.h"
#include "sph/terms/mixture_density_diffusion.h"
#include "sph/terms/mixture_stress_divergence.h"
#include "sph/terms/pore_pressure_force.h"
#include "sph/terms/pore_water_pressure.h"
#include "sph/terms/wall_effective_stress.h"

namespace sph::terms {

template <int D>
MixtureTermListOf<D> soil_water_terms(const Parameters& p, const SoilWaterMaterialOf<D>& m) {
  MixtureTermListOf<D> t;
  auto add = [&](auto term) { t.push_back(std::move(term)); };
  // The density rates of both phases.
  add(std::make_unique<PhaseContinuityOf<D>>(kWaterPhase));
  add(std::make_unique<PhaseContinuityOf<D>>(kSoilPhase));
  if (p.density_diffusion > 0)
    add(std::make_unique<MixtureDensityDiffusionOf<D>>(p.density_diffusion, p.smoothing_length,
                                                        m.eos, p.density));
  // The state of the new densities: the pore water's pressure, the walls' effective stress.
  add(std::make_unique<PoreWaterPressureOf<D>>(m.eos));
  add(std::make_unique<WallEffectiveStressOf<D>>(1.0 - p.density / p.soil_density,
                                                 m.head_water * (p.density / m.rho_soil_wall)));
  // The forces: the pore pressure's set each phase's acceleration, the others add.
  add(std::make_unique<WaterPressureForceOf<D>>(m.head_water));
  add(std::make_unique<PorePressureForceOf<D>>(p.soil_density, m.head_soil));
  add(std::make_unique<MixtureStressDivergenceOf<D>>());
  if (m.av_soil.a > 0 || m.av_soil.b > 0)
    add(std::make_unique<PhaseArtificialViscosityOf<D>>(kSoilPhase, m.av_soil));
  if (m.av_water.a > 0)
    add(std::make_unique<PhaseArtificialViscosityOf<D>>(kWaterPhase, m.av_water));
  return t;
}

template MixtureTermListOf<2> soil_water_terms<2>(const Parameters&, const SoilWaterMaterialOf<2>&);
template MixtureTermListOf<3> soil_water_terms<3>(const Parameters&, const SoilWaterMaterialOf<3>&);

}  // namespace sph::terms
