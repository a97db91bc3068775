#pragma once
// Bingham soil as an equivalent Newtonian fluid (book 4.2.1, Uzuoka et al. 1998):
//   eta' = eta0 + tau_y / gamma_dot                       (eq. 4.6)
//   eta' = eta_max   where that exceeds eta_max            (eq. 4.7)
//   tau_y = sigma_n tan(phi) + c                          (eqs. 4.8-4.10)
// sigma_n is the particle's pressure (compression positive), cut at zero: a free surface or a
// tensile particle keeps only its cohesion. gamma_dot is the shear-rate invariant of the SPH
// strain-rate tensor D = (grad u + grad u^T) / 2 (eqs. 7.1-7.3), in its deviatoric plane form
//   gamma_dot = sqrt(2 D':D') = sqrt((Dxx - Dyy)^2 + 4 Dxy^2),
// which is 2 sqrt(D_II') (D_II of eq. 7.3 taken on the deviator D') and equals the engineering
// shear rate du/dy in simple shear; the book's per-direction form (eq. 4.12) is not used.
// gamma_dot -> 0 needs no special value: eta_max is returned whenever
// gamma_dot (eta_max - eta0) <= tau_y, so nothing is divided by a vanishing rate.
#include <vector>

#include "sph/config/parameters.h"
#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"
#include "sph/physics/viscosity_law.h"

namespace sph::physics {

struct BinghamMaterial {
  double eta0 = 1.0;          // viscosity after yield [Pa s]
  double cohesion = 0.0;      // c [Pa]
  double tan_phi = 0.0;       // tan of the internal friction angle
  double eta_max = 1.0e8;     // cap of eq. 4.7 [Pa s]
};

BinghamMaterial bingham_material(const Parameters& p);

// tau_y = max(sigma_n, 0) tan(phi) + c (eq. 4.8).
double bingham_yield_stress(const BinghamMaterial& m, double sigma_n);

// eq. 4.6 capped by eq. 4.7; safe for gamma_dot = 0 (returns eta_max).
double bingham_equivalent_viscosity(const BinghamMaterial& m, double tau_y, double gamma_dot);

// gamma_dot per particle from the SPH velocity gradient
//   grad u_i = sum_j (m_j / rho_j) (u_j - u_i) (x) grad_i W_ij,
// a wall neighbour j entering with the no-slip relative velocity of Morris et al. (1997),
// u_j - u_i = -beta (u_i - v_wall) (eqs. 2.117-2.120), or left out with slip_walls (Coulomb
// walls, wall_friction_coulomb.h). Boundary particles get 0.
// 3D: gamma_dot = sqrt(2 D':D') with the 3D deviator D' = D - tr(D) I / 3.
template <int D>
void shear_rate(const ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pairs,
                const std::vector<double>& rho, double dx, double beta_max,
                std::vector<double>& gamma_dot, bool slip_walls = false);

// The ViscosityLaw of the projection scheme for NNB = 2: mu_i = eta'_i for material particles
// from gamma_dot and the pressure at the start of the step; mu = eta0 on boundary particles (a
// wall does not yield; its viscosity only enters the Morris pair coefficient, where the
// material's eta' dominates when it is stiff). A material with c = 0 and phi = 0 has no yield
// stress: mu = eta0 everywhere, at rest too, and no shear rate is computed.
template <int D = 2>
ViscosityLawOf<D> bingham_viscosity(const Parameters& p);

}  // namespace sph::physics
