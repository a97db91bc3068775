#pragma once
// Laminar viscosity of Morris, Fox and Zhu (1997): the viscous term (1/rho) div(mu grad v) of
// eq. 2.29 as sum_j m_j (mu_i + mu_j) / (rho_i rho_j) * r_ij.grad_i W_ij / (r_ij^2 + 0.01 h^2) * v_ij.
// Against a wall particle, v_ij is the no-slip relative velocity of eqs. 2.117-2.120
// (wall_noslip_morris1997): beta (v_i - v_wall), beta = min(beta_max, 1 + d_B / d_A).
//
// The Morris pair force lies along v_ij, not along r_ij, so it does not conserve angular
// momentum: a rigid rotation (v_ij = omega x r_ij) meets a torque from every pair, all of one
// sign. With the Bingham cap (eta_max = 1e8 Pa s) an unyielded block cannot turn: a rigid block
// set on its corner stays standing, and one that reaches the toe of a slope slides on on its
// nose. `viscous_form central` (VISCFORM) takes instead the central form of Monaghan (2005,
// Rep. Prog. Phys. 68, sec. 6; Espanol and Revenga 2003, Phys. Rev. E 67):
//   sum_j (D + 2) m_j (mu_i + mu_j) / (rho_i rho_j) * F_ij * (v_ij . r_ij) r_ij / r_ij^2,
// F_ij = r_ij.grad_i W_ij / (r_ij^2 + 0.01 h^2), whose pair force lies along r_ij and vanishes
// for a rigid rotation. A Taylor expansion gives (1/rho)(mu lap v + 2 mu grad div v): the
// Laplacian of the Morris form for a divergence-free field, plus a bulk term that the pressure
// projection leaves at zero. The velocity components couple (D x D blocks per pair in the
// implicit step). Its shear response rests on the kernel's fourth moments, which a square
// lattice at h = 1.2 dx misses by 20 % (0.80 of the isotropic value; 0.94 at h = 1.5 dx), and
// a wall particle straight below a particle transmits no shear through it, so wall pairs keep
// the Morris form (a wall is external: its torque on the material is the wall's traction).
// The Morris form stays the default: the book's, and exact in shear on a lattice. Taking the
// central form only where it matters was tried and not kept: between particles at the Bingham
// cap (a block's contact corner yields for a step, its Morris pairs lock the turn) or between
// pairs stiff within a step (mu >= rho h^2 / dt: the Poiseuille plug 9 % fast, a slump at
// h = dx unstable); docs/physics-bingham.md, "Rigid blocks that turn".
#include <vector>

#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"
#include "sph/physics/wall_friction_coulomb.h"

namespace sph::physics {

template <int D>
struct ViscosityInputOf {
  const ParticleSetOf<D>& particles;
  const neighbors::PairListOf<Vec<D>>& pairs;
  const std::vector<double>& rho;
  const std::vector<double>& mu;      // dynamic viscosity per particle [Pa s]
  double h;
  double dx;
  double beta_max;                    // eq. 2.120
  // Coulomb walls (wall_friction_coulomb.h): false drops the viscous wall pairs, and drag
  // (null: none) is the walls' implicit friction drag.
  bool viscous_walls = true;
  const WallDragOf<D>* drag = nullptr;
  // The implicit step's solver: false the sparse Cholesky / scaled ICCG of
  // viscosity_implicit.h, true CG with hypre's BoomerAMG (`viscous_solver amg`).
  bool amg = false;
  int amg_reuse = 1;   // steps one BoomerAMG hierarchy serves (physics/pressure_solver_amg.h)
  // `viscous_form central`: material pairs take the central (angular-momentum conserving)
  // form above; wall pairs keep the Morris form.
  bool central = false;
  // `wall_viscosity material`: a no-slip wall pair takes the material particle's viscosity,
  // 2 mu_i (the wall particle as the mirror image of the material, Morris et al. 1997), in
  // place of mu_i + mu_wall (the wall at its own mu, eta0 for a Bingham soil). The two agree
  // for one mu (water). For a Bingham soil the wall's eta0 holds a yielding bed with a fraction
  // of its shear: the Bingham Poiseuille plug error is 0.03 / 7.4 / 5.2 % at 1 cm / 5 / 2.5 mm
  // with the wall's mu (a cancellation at 1 cm: the first row slips, the shear zone is stiff)
  // and 35 / 2.3 / 0.63 % with the material's (docs/validation-bingham.md).
  bool mirror_wall_viscosity = false;
};

// The viscosity of pair (i, j) in the Morris coefficient, mu_i + mu_j, or 2 mu_i against a wall
// particle with `wall_viscosity material`; the explicit term and the implicit step share it.
template <int D>
inline double pair_viscosity(const ViscosityInputOf<D>& in, int i, int j) {
  return in.mirror_wall_viscosity && in.particles.is_boundary(j) ? 2.0 * in.mu[i]
                                                                 : in.mu[i] + in.mu[j];
}

// The no-slip factor beta of eq. 2.120 for material point x against boundary particle j.
using ViscosityInput = ViscosityInputOf<2>;

template <int D>
double noslip_factor(const ParticleSetOf<D>& s, int j, Vec<D> x, double dx, double beta_max);

// Adds the viscous acceleration of every material particle to acc; if gauge_force is given,
// adds to gauge_force[g - 1] the viscous force the material exerts on gauge g [N/m].
template <int D>
void add_viscous_acceleration(const ViscosityInputOf<D>& in, std::vector<Vec<D>>& acc,
                              std::vector<Vec<D>>* gauge_force);

}  // namespace sph::physics
