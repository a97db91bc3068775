#pragma once
// Pressure of the wall particles of the weakly compressible scheme (Adami, Hu and Adams 2012,
// eq. 27, fixed walls): each wall particle w takes the kernel average of its material
// neighbours' pressures, each carried hydrostatically to it,
//   p_w = sum_f (p_f + rho_f g . (x_w - x_f)) W_wf / sum_f W_wf,
// and the density of that pressure by the equation of state, so that the symmetric pressure
// gradient (2.22) pushes the material off the wall with the force of the pressure it carries.
// A wall particle with no material neighbour keeps p = 0, rho = rho0. Negative averages are cut
// to 0: a wall does not pull the material towards it.
#include <vector>

#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"
#include "sph/physics/equation_of_state_tait.h"

namespace sph::physics {

// Sets p[w] and rho[w] of every boundary particle w; material entries are left alone.
template <int D>
void wall_pressure(const ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pairs,
                   const TaitEOS& eos, Vec<D> g, std::vector<double>& p, std::vector<double>& rho);

}  // namespace sph::physics
