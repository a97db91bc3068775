#pragma once
// Wall normals and layer numbers of boundary particles given without them (the book's 1.dat):
// from the particles alone. Sample points on a grid of dx/2 over the particles' box that lie
// farther than 0.8 dx from every boundary particle are open space; those connected (through
// open space, inside the box) to a material particle are the flow's side. Layer 0 are the
// boundary particles with open flow-side space within 1.55 dx, and each further layer the
// boundary particles within 1.5 dx of the one before, so that a diagonal corner particle is one
// row behind, as discretize lays it. A particle's normal is the direction across its row (the
// principal axis of the same-layer particles within 2.5 dx), turned to the flow's side, or,
// alone in its row, the direction to the open flow-side point nearest it. A boundary particle
// with no flow-side point within 10 dx keeps normal 0 and is counted.
#include "sph/particles/particle_set.h"

namespace sph::geometry {

struct WallNormalsReport {
  int walls = 0;        // boundary particles
  int layers = 0;       // deepest layer + 1
  int unresolved = 0;   // boundary particles without a flow-side point within 10 dx
};

WallNormalsReport derive_wall_normals(ParticleSet& s, double dx);

}  // namespace sph::geometry
