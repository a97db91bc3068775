#pragma once
// What fc does (book 3.1, fc.exe): from the particles of 1.dat and the parameters of 2.dat,
// the initial state dlsph starts from.
//  - mass m = rho0 / n0 for every particle, n0 the kernel number density of the initial
//    lattice, so that a fully supported particle sums to rho0 (eq. 2.51);
//  - density by summation (walls and material together, as dlsph sums it);
//  - free-surface flags (eq. 2.115) for the hydrodynamic modes;
//  - pressure: hydrostatic, rho0 |g| d with d the depth below the material surface above the
//    particle, measured along gravity (NNB modes);
//  - stress: geostatic sigma_v = -rho0 |g| d, sigma_h = K0 sigma_v when K0 > 0, zero when
//    K0 = 0; for Modified Cam-Clay without K0 an isotropic p0, with p_c = OCR p (EP modes).
#include <string>
#include <vector>

#include "sph/config/parameters.h"
#include "sph/particles/particle_set.h"

namespace sph::model {

struct InitialReport {
  int free_surface = 0;
  double mass = 0.0;            // per particle [kg/m in 2D, kg in 3D]
  double density_min = 0.0, density_max = 0.0;  // material particles, by summation
  double max_pressure = 0.0;    // hydrostatic pressure or vertical stress magnitude [Pa]
};

template <int D>
InitialReport initial_state(ParticleSetOf<D>& s, const Parameters& p);

// Depth of each material particle below the material surface above it, along gravity;
// 0 for boundary particles. Columns are one spacing wide.
template <int D>
std::vector<double> depth_below_surface(const ParticleSetOf<D>& s, Vec<D> g, double dx);

}  // namespace sph::model
