#pragma once
// Pressure acceleration in the symmetric form of book eq. 2.22 with sigma = -p I:
//   a_i = - sum_j m_j (p_i / rho_i^2 + p_j / rho_j^2) grad_i W_ij,
// which conserves momentum pairwise, so that the force on a gauge is the exact opposite of
// what its wall particles exert on the material.
#include <vector>

#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"

namespace sph::physics {

// Sets acc_i for material particles (boundary entries are left untouched); adds the pressure
// force the material exerts on gauge g to gauge_force[g - 1] if given [N/m].
template <int D>
void pressure_acceleration(const ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pairs,
                           const std::vector<double>& rho, const std::vector<double>& p,
                           std::vector<Vec<D>>& acc, std::vector<Vec<D>>* gauge_force);

}  // namespace sph::physics
