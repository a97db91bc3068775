#pragma once
// The term list of the soil-water scheme (schemes/soil_water_coupled), from the parameters and
// the scheme's material state: the water's equation of state (c0 resolved at its start), the two
// phases' artificial viscosities, the head gradient's pull on each phase, and the skeleton's
// partial density (the walls as the soil sees them).
#include "sph/config/parameters.h"
#include "sph/physics/artificial_viscosity_monaghan.h"
#include "sph/physics/equation_of_state_tait.h"
#include "sph/terms/mixture_term.h"

namespace sph::terms {

template <int D>
struct SoilWaterMaterialOf {
  const physics::TaitEOS& eos;              // held by reference: c0 is resolved at the start
  physics::MonaghanViscosity av_soil, av_water;
  Vec<D> head_water, head_soil;             // the head gradient's pull per unit mass [m/s2]
  double rho_soil_wall = 0.0;               // (1 - n) rho_s
};

template <int D>
MixtureTermListOf<D> soil_water_terms(const Parameters& p, const SoilWaterMaterialOf<D>& m);

}  // namespace sph::terms
