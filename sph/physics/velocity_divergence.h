#pragma once
// The SPH divergence of a velocity field (book eq. 2.18 with the difference form that vanishes
// for a uniform field): div u_i = -(1/rho_i) sum_j m_j (u_i - u_j) . grad_i W_ij, over every
// neighbour, walls included with their own (prescribed) velocity.
#include <vector>

#include "sph/neighbors/pair_list.h"

namespace sph::physics {

template <int D = 2>
void velocity_divergence(const neighbors::PairListOf<Vec<D>>& pairs, const std::vector<double>& m,
                         const std::vector<double>& rho, const std::vector<Vec<D>>& u,
                         std::vector<double>& div);

}  // namespace sph::physics
