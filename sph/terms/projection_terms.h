#pragma once
// The term list of the projection scheme (schemes/projection_isph), in the order each stage
// runs them, from the parameters: the viscosity (with its law), the free-surface flags, the
// projection, and the options a scene asks for (XSPH, shifting); the wall guard last.
#include <string>

#include "sph/config/parameters.h"
#include "sph/kernels/kernels.h"
#include "sph/physics/viscosity_law.h"
#include "sph/terms/projection_term.h"

namespace sph::terms {

// p must outlive the terms (the scheme owns both).
template <int D>
ProjectionTermListOf<D> projection_terms(const Parameters& p, const kernels::Kernel<D>& kernel,
                                         physics::ViscosityLawOf<D> law, std::string law_name);

}  // namespace sph::terms
