#pragma once
// Laminar viscosity of Morris, Fox and Zhu (1997): the viscous term (1/rho) div(mu grad v) of
// eq. 2.29 as sum_j m_j (mu_i + mu_j) / (rho_i rho_j) * r_ij.grad_i W_ij / (r_ij^2 + 0.01 h^2) * v_ij.
// Against a wall particle, v_ij is the no-slip relative velocity of eqs. 2.117-2.120
// (wall_noslip_morris1997): beta (v_i - v_wall), beta = min(beta_max, 1 + d_B / d_A).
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
};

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
