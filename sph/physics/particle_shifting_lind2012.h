#pragma once
// Fickian particle shifting of Lind, Xu, Stansby and Rogers (2012), J. Comput. Phys. 231,
// after Xu et al. (2009): each material particle moves by
//   dr_i = -D grad C_i,   D = A h |u_i| dt,
//   grad C_i = sum_j (1 + R (W_ij / W(dx))^n) (m_j / rho_j) grad_i W_ij,   R = 0.2, n = 4,
// down the gradient of the particle concentration, which keeps the distribution near the
// regular lattice the projection scheme is accurate on. The R term (Lind et al. 2012, eq. 13,
// after Monaghan's anti-clumping term) pushes apart pairs closer than dx, which the
// concentration alone does not see in a lattice stretched one way and packed the other (the
// strings of a spreading deposit: same number density, neighbours 0.5 dx apart). On the free
// surface only the component tangential to the surface (normal along grad C) is kept. A
// shift is capped at 0.1 dx. Not in the book: an option (`shifting` A, 0 = off).
#include <vector>

#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"

namespace sph::physics {

// Returns the largest shift [m].
template <int D>
double shift_particles(ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pairs,
                       const std::vector<double>& rho, const std::vector<char>& free_surface,
                       double A, double h, double dx, double dt, double w_dx);

}  // namespace sph::physics
