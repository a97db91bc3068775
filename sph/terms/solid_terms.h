#pragma once
// The force terms of the explicit solid scheme (schemes/solid_explicit.h), in the order the
// scheme evaluates them; one line per term, with the condition a scene has it under. The
// density, the velocity gradient and the law's stress update are the scheme's integrator
// stages (the density is a summation in most scenes, not a rate).
#include "sph/config/parameters.h"
#include "sph/physics/artificial_viscosity_monaghan.h"
#include "sph/physics/kernel_correction.h"
#include "sph/terms/term.h"

namespace sph::terms {

// The artificial viscosity of the solid scheme's parameters (AVALPHA, AVBETA, AVEPS, h): the
// term's, and the gauges' share of it in the scheme.
physics::MonaghanViscosity solid_artificial_viscosity(const Parameters& p);

// corrections: the scheme's kernel-gradient corrections when STRDIV is corrected, else null.
template <int D>
TermListOf<D> solid_terms(const Parameters& p, double w_dx,
                          const std::vector<physics::CorrectionMatrix<D>>* corrections);

}  // namespace sph::terms
