#pragma once
// The delta-SPH density diffusion of Molteni and Colagrossi (2009), added to the continuity
// rate (2.55) of the weakly compressible scheme:
//   D_i = 2 delta h c0 sum_j (rho_ji - rho_ji^H) (x_ji . grad_i W_ij) / |x_ij|^2 m_j / rho_j,
// x_ji = x_j - x_i, rho_ji = rho_j - rho_i, over material neighbours only. Without it the
// density of a weakly compressible flow carries a checkerboard that the pressure inherits.
// rho_ji^H = rho0 g . x_ji / c0^2 is the hydrostatic part of the difference (the linearised
// correction of Fourtakas et al. 2019): the plain term diffuses the hydrostatic density
// gradient too, and next to a free surface, where the support is truncated, that drives a
// tank at rest out of equilibrium.
// The term is a sum of antisymmetric pair fluxes, so sum_i m_i D_i / rho_i = 0: mass is kept.
#include <vector>

#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"

namespace sph::physics {

template <int D>
struct DensityDiffusionOf {
  double delta = 0.1;
  double h = 0.0;      // smoothing length [m]
  double c0 = 0.0;     // sound speed [m/s]
  double rho0 = 1000.0;
  Vec<D> g;            // body acceleration [m/s2], for the hydrostatic part
};

// drho_dt[i] += D_i for every material particle i.
using DensityDiffusion = DensityDiffusionOf<2>;

template <int D>
void add_density_diffusion(const DensityDiffusionOf<D>& dd, const ParticleSetOf<D>& s,
                           const neighbors::PairListOf<Vec<D>>& pairs, const std::vector<double>& rho,
                           std::vector<double>& drho_dt);

}  // namespace sph::physics
