#pragma once
// The size of a scene before it is discretised: how many particles its contours and walls will
// give, and the memory a run of that many takes, so that a spacing far too fine for the machine
// is refused with the numbers instead of failing in the allocator minutes later.
#include <cstdint>

#include "sph/geometry/scene.h"

namespace sph::geometry {

// Material lattice points (contour areas over dx^D), wall layers (polyline lengths times
// layers over dx), in 3D times the width in spacings plus the end walls; a 3D terrain counts
// its crop region's columns times (wall layers + 1). 0 when the scene gives no size before its
// rasters are read (a 3D terrain without a crop).
double estimate_particles(const Scene& scene);

// Peak memory of a run per particle [bytes], as measured by make bench-scale at 10^5-10^6
// particles (docs/benchmarks.md: 1.8-3.0 kB in 2D, 3.4 kB in 3D), rounded up.
constexpr double kRunBytesPerParticle2 = 3000.0;
constexpr double kRunBytesPerParticle3 = 4000.0;

}  // namespace sph::geometry
