#pragma once
// XSPH velocity smoothing of Monaghan (1992), book eq. 2.116:
// v_hat_i = v_i + chi sum_j m_j / rho_ij (v_j - v_i) W_ij, rho_ij = (rho_i + rho_j) / 2,
// summed over material neighbours. The smoothed velocity moves the particles; the momentum
// equation keeps v (as the book says, "the acceleration equation remained unchanged").
#include <vector>

#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"

namespace sph::physics {

template <int D>
void xsph_velocity(const ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pairs,
                   const std::vector<double>& rho, const std::vector<Vec<D>>& v, double chi,
                   std::vector<Vec<D>>& v_hat);

}  // namespace sph::physics
