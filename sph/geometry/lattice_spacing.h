#pragma once
// The particle spacing of a set given without one (the book's 1.dat and 2.dat hold no DX): the
// median distance from each particle to its nearest neighbour, which is dx on the lattice
// discretize and the book's program lay.
#include <vector>

#include "sph/core/vec2.h"

namespace sph::geometry {

struct SpacingEstimate {
  double spacing = 0.0;     // median nearest-neighbour distance [m]
  double off_lattice = 0.0; // share of particles whose nearest neighbour is more than 10 % off it
};

// Needs at least two distinct points; throws std::invalid_argument otherwise.
SpacingEstimate lattice_spacing(const std::vector<Vec2>& x);

// The distance from each point to its nearest other point (infinity for a point alone, or for
// all points when fewer than two); coincident points are skipped. Cells of the set's mean
// spacing, searched in rings outward: about N log N for any distribution.
std::vector<double> nearest_neighbour_distances(const std::vector<Vec2>& x);

}  // namespace sph::geometry
