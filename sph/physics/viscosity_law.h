#pragma once
// A viscosity law of the hydrodynamic modes: fills mu[i] [Pa s] for every particle from the
// state at the start of a step (pairs at x^n, summation density rho, pressure p) and returns
// the largest value over material particles. Newtonian water (NNB = 1) and the Bingham soil of
// bingham_uzuoka1998 (NNB = 2) are the two; the projection scheme takes either.
#include <functional>
#include <vector>

#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"

namespace sph::physics {

template <int D>
using ViscosityLawOf =
    std::function<double(const ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pairs,
                         const std::vector<double>& rho, std::vector<double>& mu)>;
using ViscosityLaw = ViscosityLawOf<2>;

}  // namespace sph::physics
