#pragma once
// What boundary particles present to the material in the solid scheme (docs/physics-ep.md):
//
// Velocity. A boundary particle keeps its prescribed velocity (1.dat) in every component its
// degree-of-freedom flag pnbf fixes (book 2.5.4: 1 fixes x, 2 fixes y, 3 both). In a free
// component it presents the Shepard average of the velocities of its material neighbours, so
// that the wall does not resist motion in that direction (a roller, free-slip). Its position
// moves with the prescribed velocity only.
//
// Stress. Boundary particles carry their own stress, integrated by the scheme with the same
// law as the material from their own velocity gradient (taken with the gradient correction
// of velocity_gradient.h, exact for a linear field in a truncated support). A frame driven
// with a homogeneous velocity field (the shear box of book Fig. 4.28) thus carries the
// homogeneous stress of that deformation and drags the material through the stress term of
// eq. 2.59; a fixed wall picks up the stress of the material pressing on it.
//
// 3D (z vertical, the section's y axis): pnbf 1 fixes x, 2 fixes z, 3 fixes all three
// components, 4 fixes y alone (a roller across the section); y (across the extruded section)
// is free unless pnbf is 3 or 4.
#include <vector>

#include "sph/core/vec.h"
#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"

namespace sph::physics {

// v_out = v for material particles; the presented velocity above for boundary particles,
// from their prescribed velocity v_prescribed. With `mirror`, a fixed component presents the
// prescribed value mirrored about the Shepard average instead, 2 v_prescribed - v_avg (the
// no-slip wall velocity of Adami et al. 2012): a velocity field that vanishes at the wall line
// is then continued through it, so that the velocity gradient of the material's first rows
// is not cut short by walls at rest.
template <int D>
void boundary_presented_velocity(const ParticleSetOf<D>& s,
                                 const neighbors::PairListOf<Vec<D>>& pairs,
                                 const std::vector<double>& rho, const std::vector<Vec<D>>& v,
                                 const std::vector<Vec<D>>& v_prescribed,
                                 std::vector<Vec<D>>& v_out, bool mirror = false);

}  // namespace sph::physics
