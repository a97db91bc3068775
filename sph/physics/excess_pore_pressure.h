#pragma once
// The excess pore pressure of the soil-water mode (book 6.2: "the dissipation of excess pore
// pressure"): the pore pressure less its hydrostatic part under the water's free surface,
//   u_e = p - rho_w |g| max(0, eta - z),
// z the elevation along -g, eta the free surface of the water above the point: the highest
// water particle (plus half a spacing) in the column of width 3 dx around it, the columns
// taken across g (tilted with a tilted gravity). A liquefied layer (EXCESS 1) starts with
// u_e equal to the buoyant weight of the soil above; a drained layer at rest has u_e = 0.
// Walls get 0; a particle with no water in its column keeps p (no hydrostatic part).
#include <vector>

#include "sph/core/vec.h"

namespace sph::physics {

// water: 1 at the water particles; wall: 1 at the walls (they get 0); dx: the lattice
// spacing (the column width and half the top particle's layer).
template <int D>
void excess_pore_pressure(const std::vector<Vec<D>>& x, const std::vector<double>& p,
                          const std::vector<char>& water, const std::vector<char>& wall,
                          const Vec<D>& g, double rho_w, double dx, std::vector<double>& out);

}  // namespace sph::physics
