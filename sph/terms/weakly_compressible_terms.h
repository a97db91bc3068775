#pragma once
// The term list of the weakly compressible water (schemes/weakly_compressible.h), in the
// order the scheme evaluates them; one line per term, each with the parameters it owns and
// the condition under which a scene has it.
#include "sph/config/parameters.h"
#include "sph/terms/term.h"

namespace sph::terms {

template <int D>
TermListOf<D> weakly_compressible_terms(const Parameters& p, const FluidOf<D>& fluid);

}  // namespace sph::terms
