#pragma once
// Measures of a collapsing column (book 4.1.2, Martin and Moyce 1952): the surge front z and
// the residual height eta at the wall, from the material particles of one snapshot. A particle
// stands for a cell of side dx, so the water surface lies half a spacing beyond its centre.
#include <vector>

#include "sph/core/vec.h"

namespace sph::analysis {

// Largest x + dx/2 over particles with at least `min_neighbors` others within 1.5 dx:
// detached droplets ahead of the surge do not count as the front. In 3D (Vec3) the neighbours
// are counted in space, so that a droplet is not joined to the particles of other slabs that
// a projection onto the x-z section would put next to it.
template <class V>
double surge_front(const std::vector<V>& material, double dx, int min_neighbors = 2);

// Largest y + dx/2 over particles within 1.5 dx of the wall at x_wall (the column height).
double column_height(const std::vector<Vec2>& material, double x_wall, double dx);

}  // namespace sph::analysis
