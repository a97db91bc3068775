#pragma once
// Free-surface detection of book eq. 2.115: a particle whose density falls below beta * rho0
// (0.8 <= beta <= 0.98) lies on the free surface and gets the Dirichlet condition p = 0.
#include <vector>

#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"

namespace sph::physics {

// Returns the number of flagged particles.
int flag_free_surface(const std::vector<double>& rho, double rho0, double beta,
                      std::vector<char>& flag);

// The geometric criterion of Lee et al. (2008), J. Comput. Phys. 227: the divergence of the
// position, div r_i = sum_j V_j (x_j - x_i).grad_i W_ij with V_j = m_j / rho0, is D inside the
// fluid and falls to about half of it on the surface, however the surface rows are packed; a
// material particle with div r_i < `limit` and rho_i < rho0 is flagged as well (added to
// `flag`; limit 0: off). The density criterion alone lets the surface of a tank at rest settle
// into rows packed up to the threshold, where the flags flicker from step to step and with
// them the Dirichlet rows of the pressure solve (the whole column's pressure jumps). The
// density bound: a surface particle pressed against its neighbours (rho_i >= rho0) keeps its
// pressure row, or nothing pushes it apart from them; without it, clusters of p = 0 particles
// formed on the tank's surface (summation density up to 1.6 rho0) and moved at 0.18 sqrt(g H).
//
// A particle alone, or nearly so, at a wall: its summation density counts the wall particles,
// so it may read rho_i >= rho0 and keep its pressure row, and the pressure solve then drives it
// off the wall faster than it came (a lone front reaching the far wall of data/ritter left it
// at 2.6 times the speed its fall allows). So a material particle whose material neighbours
// alone give a divergence below `alone` (D with a full support of material, about D/2 on a flat
// surface, 0 alone; 0: off) is flagged whatever its density. Both sums are taken in one pass
// over the pairs. Returns the number flagged in all.
template <int D>
int flag_free_surface_divergence(const ParticleSetOf<D>& s,
                                 const neighbors::PairListOf<Vec<D>>& pairs,
                                 const std::vector<double>& rho, double rho0, double limit,
                                 double alone, std::vector<char>& flag);

}  // namespace sph::physics
