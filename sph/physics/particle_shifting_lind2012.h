#pragma once
// Fickian particle shifting of Lind, Xu, Stansby and Rogers (2012), J. Comput. Phys. 231,
// after Xu et al. (2009): each material particle moves by
//   dr_i = -D grad C_i,   grad C_i = sum_j (m_j / rho_j) grad_i W_ij,   D = A h |u_i| dt,
// down the gradient of the particle concentration, which keeps the distribution near the
// regular lattice the projection scheme is accurate on. On the free surface only the
// component tangential to the surface (normal along grad C) is kept. A shift is capped at
// 0.1 dx. Not in the book: an option (`shifting` A, 0 = off).
#include <vector>

#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"

namespace sph::physics {

// Returns the largest shift [m].
template <int D>
double shift_particles(ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pairs,
                       const std::vector<double>& rho, const std::vector<char>& free_surface,
                       double A, double h, double dx, double dt);

}  // namespace sph::physics
