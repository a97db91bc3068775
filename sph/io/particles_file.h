#pragma once
// 1.dat: one particle a line, "id x y vx vy pmat pnbf layer nx ny gauge" in 2D and
// "id x y z vx vy vz pmat pnbf layer nx ny nz gauge" in 3D (docs/formats.md).
#include <string>

#include "sph/particles/particle_set.h"

namespace sph::io {

template <int D>
void write_particles(const std::string& path, const ParticleSetOf<D>& set,
                     const std::string& provenance, const std::string& from = "");
// Reads the geometry fields; checks ids run 1..N, flags, normals and finiteness. A file of
// the other dimension (11 against 14 columns) is refused with the reason.
template <int D = 2>
ParticleSetOf<D> read_particles(const std::string& path);

}  // namespace sph::io
