#pragma once
// A last line of defence that keeps material particles on their side of every wall: a
// particle found closer than `min_gap` to a wall line (or inside the boundary layers) is put
// back at min_gap and loses its velocity component into the wall (relative to the wall's own
// velocity). In flows the pressure and no-slip terms keep particles away and this does
// nothing; it counts what it corrects, and the run reports the count.
#include <vector>

#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"

namespace sph::physics {

// Returns the number of particles corrected.
template <int D>
int guard_wall_penetration(ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pairs, double dx,
                           double min_gap);

}  // namespace sph::physics
