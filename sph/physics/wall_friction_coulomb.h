#pragma once
// Coulomb friction between a soil (NNB = 2) and its walls (`wall_friction DELTA`, 2.dat
// WALLPHI). With the no-slip walls of Morris et al. (1997, eqs. 2.117-2.120) a soil that sticks
// to the bed can flow only by shearing itself, which a Mohr-Coulomb soil does only on slopes
// steeper than its friction angle phi; a flume bed smoother than the soil lets the mass slide
// on it. With Coulomb walls the wall pairs carry no viscosity (the wall neither sticks nor
// enters the shear rate of eq. 7.3); the wall acts by its pressure and by a friction drag on
// each material particle i next to it,
//   f_i = -k_i (u_i - v_wall,i),   k_i = tan(delta) N_i / max(|u_i - v_wall,i|, u_stick),
// the regularised Coulomb law in the equivalent-viscosity spirit of eqs. 4.6-4.7, with k_i from
// the slip at the start of the step: a sliding particle feels tan(delta) N_i against its
// motion; a particle at rest is held by a stiff drag, its slip shrinking by the ratio of the
// driving force to tan(delta) N_i each step while that is below 1, and growing by it (breaking
// loose within a few tens of steps) while it is above. N_i is the normal force the wall particles' pressure
// exerts on i: the wall pairs of the symmetric pressure gradient (eq. 2.22) on the mean inward
// wall normal of its wall neighbours, from the pressure just solved. The drag enters the
// implicit viscous half-step after the pressure correction (projection_isph.h) with the
// impulse of the whole step, so the whole mass, not only its first row, is held or braked
// within the step.
#include <vector>

#include "sph/core/vec.h"
#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"

namespace sph::physics {

// Speed below which a particle counts as sticking to the wall [m/s].
constexpr double kWallStickSpeed = 1e-6;

template <int D>
struct WallDragOf {
  std::vector<double> k;       // drag coefficient [N s/m per metre of width]; 0: no contact
  std::vector<Vec<D>> v_wall;  // velocity of the wall next to the particle [m/s]
  std::vector<int> gauge;      // gauge of the nearest wall particle (0: none)
  // The implicit step applies impulse_factor x its dt of drag (2 when the drag of a whole
  // step is applied in one half of a split step).
  double impulse_factor = 1.0;
};
using WallDrag = WallDragOf<2>;

// The drag of every material particle from the pairs and pressure p given and the velocities
// s.v (the slip of the last step: a particle that stuck stays held).
template <int D>
void coulomb_wall_drag(const ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pairs,
                       const std::vector<double>& rho, const std::vector<double>& p,
                       double tan_delta, WallDragOf<D>& drag);

// Adds the drag force the material exerts on the walls at velocities u to gauge_force [N/m].
template <int D>
void add_wall_drag_gauge_force(const WallDragOf<D>& drag, const std::vector<Vec<D>>& u,
                               std::vector<Vec<D>>& gauge_force);

}  // namespace sph::physics
