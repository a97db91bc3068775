#pragma once
// Distances to the wall line for the pseudo-boundary particles of book 2.5.6. A boundary
// particle of layer k lies (k + 1/2) dx outside the wall line along -normal; the tangent
// plane of Morris et al. (1997) through the wall line is what d_A and d_B are measured from.
#include "sph/particles/particle_set.h"

namespace sph::physics {

// d_B: distance of boundary particle j behind the wall line.
template <int D>
inline double wall_depth(const ParticleSetOf<D>& s, int j, double dx) {
  return (s.layer[j] + 0.5) * dx;
}
// d_A: signed distance of point x in front of the wall line of boundary particle j.
template <int D>
inline double wall_distance(const ParticleSetOf<D>& s, int j, Vec<D> x, double dx) {
  return dot(x - s.x[j], s.normal[j]) - wall_depth(s, j, dx);
}

}  // namespace sph::physics
