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
//
// A shifted particle samples the flow at its new place: its velocity is corrected by the
// Taylor step of Lind et al. (2012, sec. 3.3),
//   v_i <- v_i + (grad v)_i dr_i,   (grad v)_i = (sum_j V_j (v_j - v_i) (x) grad_i W_ij) B_i^-1,
// with the kernel correction B_i of velocity_gradient.h (exact for a linear field on a free
// face or at a wall; walls present their own velocity, so a no-slip bed's shear is seen).
// Without it (`shift_velocity 0`) a particle shifted across a shear layer carries its old
// layer's velocity to the new one, a diffusion of momentum that slows a sheared flow.
#include <vector>

#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"
#include "sph/physics/jaumann_rate.h"

namespace sph::physics {

// The work arrays of a shift, kept between steps so that shifting allocates nothing.
template <int D>
struct ShiftWork {
  std::vector<Vec<D>> shift;
  std::vector<char> material;
  std::vector<VelocityGradientOf<D>> L;
};

// Moves the material particles and, with `correct_velocity`, corrects their velocities by the
// Taylor step; returns the largest shift [m].
template <int D>
double shift_particles(ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pairs,
                       const std::vector<double>& rho, const std::vector<char>& free_surface,
                       double A, double h, double dx, double dt, double w_dx,
                       bool correct_velocity, ShiftWork<D>& work);

}  // namespace sph::physics
