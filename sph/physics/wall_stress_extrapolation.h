#pragma once
// The stress of fixed walls in the solid scheme, set from the material next to them every
// step instead of integrated by the wall particles themselves (issue "numerical defects", 1):
// a wall particle w takes the Shepard average of its material neighbours' stresses, each
// carried to it along gravity as a hydrostatic column would (Adami et al. 2012, extended from
// the pressure to the stress as in the geomaterial walls of Bui and Nguyen 2021, and Zhan,
// Peng, Milledge et al. 2019):
//   sigma_w = sum_f V_f W_wf (sigma_f - rho_f (g . (x_w - x_f)) I) / sum_f V_f W_wf.
// A floor under a column at rest then carries rho g H and its stress varies with the material
// above it, so the traction it exerts is the material's own; a wall particle that integrated
// its own stress from the velocity gradient of the material sliding over it (zero wall
// velocity against a flowing layer) built up shear and normal stress that nothing relaxed
// (measured 35-45 times the overburden under a collapse runout), which lifted the flow off the
// bed and kept the runout from converging with resolution.
// A wall particle without material neighbours carries no stress. Driven walls (a shear frame
// with a prescribed velocity field) keep their integrated stress: it is how they drag the
// material (solid_boundary.h).
#include <vector>

#include "sph/core/vec.h"
#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"

namespace sph::physics {

// Sets the stress (and, for Cam-Clay, pc and the void ratio: the neighbours' averages) of every
// boundary particle i with extrapolate[i] != 0; rho is the density the terms see. 2D and 3D
// (3D: the shear components xz and yz are averaged like xy).
// `shear_force` (per unit mass, default none): a body force along the walls, such as the
// seepage force of a permeameter, which a layer at rest carries as shear: the traction
// sigma . n_w changes by -rho b_t (r . n_w) from the material to the wall (b_t the force's part
// along the wall, n_w the wall normal), so each neighbour's stress is carried to the wall with
// -rho (b_t n_w^T + n_w b_t^T)(r . n_w) besides its head.
template <int D>
void extrapolate_wall_stress(ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pairs,
                             const std::vector<double>& rho, Vec<D> g,
                             const std::vector<char>& extrapolate, Vec<D> shear_force = {});

}  // namespace sph::physics
