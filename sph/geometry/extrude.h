#pragma once
// A 3D scene (dimension 3) from its x-z section: the particles `discretize` lays in the section
// (walls with their layers and normals, material on the lattice) are repeated across y at
// y = (j + 1/2) dx, j = 0 .. width/dx - 1, the section's (x, y) becoming (x, z); with side
// walls, the two ends y < 0 and y > width get the same number of wall layers as the section's
// walls, on the section's lattice over the bounding box of its wall particles (normals +y at
// y = 0 and -y at y = width); a plate particle that lies on a gauged wall particle of the
// section (end-on) belongs to that gauge. Material particles are numbered first (slab by slab, each slab in
// the section's order), then the boundary.
#include "sph/geometry/discretize.h"
#include "sph/geometry/scene.h"

namespace sph::geometry {

// `section` is the discretization of the scene read as 2D (its points are x-z); throws
// InputError naming the width line when the width is not a whole number of spacings.
Discretization3 extrude(const Scene& scene, const Discretization& section);

// Both steps: the section, then the extrusion (or, for a `revolve` scene, the turn about
// x = 0 of geometry/revolve.h).
Discretization3 discretize3(const Scene& scene);

}  // namespace sph::geometry
