#pragma once
// A 3D scene turned about an axis (`revolve`, dimension 3): the x-z section is read as a
// half-plane (r, z), r = x >= 0, and turned about r = 0, z up. Every point of the cubic lattice
// x, y = (i + 1/2) dx, on the z rows of the section's particles, takes the kind of the section
// particle whose cell [r +- dx/2] x [z +- dx/2] holds (hypot(x, y), z): material of its id and
// initial velocity, or wall with its layer, degree-of-freedom flag, gauge and prescribed
// velocity; normals and velocities are turned with the point (a radial component along the
// radius, z kept). A column of radius R and height H is then pi R^2 H to the lattice's
// resolution, and a floor line from r = 0 to R_f a disc with the floor's layers. Material
// particles are numbered first, then the boundary; a track by point (x, z) follows the particle
// nearest to (x, 0, z).
#include "sph/geometry/discretize.h"
#include "sph/geometry/scene.h"

namespace sph::geometry {

// `section` is the discretization of the scene read as 2D (points x-z, x the radius).
Discretization3 revolve(const Scene& scene, const Discretization& section);

}  // namespace sph::geometry
