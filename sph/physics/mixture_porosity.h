#pragma once
// The porosity the water sees at a point of the soil-water mixture (book 6.1.4), from the soil
// particles around it: the soil's own porosity n_s = 1 - rho_bar_s / rho_s (its partial density
// over the grains' density), averaged with Shepard weights, where the soil fills the kernel
// support, and 1 (free water) where no soil is near:
//   n = f n_s + (1 - f),   f = min(1, 2 sum_soil V_j W_ij / (1 - sum_wall V_j W_ij))
// The soil's kernel sum sum_j V_j W_ij is 1 inside the soil and falls to 0 across its surface;
// f reaches 1 at half of it, so that inside the soil n is the normalised average, free of the
// 1-2 % ripple the raw sum has between lattice points (at the water's Tait stiffness a 1 % error
// in n is a pressure error of rho c0^2 / 100, more than the hydrostatic pressure of a model box).
// The sum is taken over the part of the support that the walls leave (1 - their kernel sum):
// soil along a wall, and in a corner, fills what is left of the support. Without it the soil
// in a 3D corner, where the walls take 7/8 of the support, summed to about 0.4: the water
// there took a porosity of 0.50 for the soil's 0.40 and crept into the corner
// (docs/validation-liquefaction.md, the layer at rest in 3D). In 2D corners (the walls' 3/4)
// the soil's sum still reached a half.
#include <algorithm>

namespace sph::physics {

// support: sum_soil V_j W_ij; weighted: sum_soil V_j n_j W_ij; walls: sum_wall V_j W_ij.
inline double mixture_porosity(double support, double weighted, double walls) {
  if (!(support > 0)) return 1.0;
  const double inside = 1.0 - walls;
  const double f = inside > support ? std::min(1.0, 2.0 * support / inside) : 1.0;
  return f * (weighted / support) + (1.0 - f);
}

}  // namespace sph::physics
