#pragma once
// Checks of a particle set against its parameters before a run: coincident particles (two
// particles closer than a tenth of the spacing), material particles with no neighbour at all
// within the kernel support are allowed (a falling drop), but a material particle outside the
// box of the boundary particles, when there are walls, is an error.
#include <string>

#include "sph/config/parameters.h"
#include "sph/particles/particle_set.h"

namespace sph::model {

// Throws InputError naming `file`, the particle's line (id + header lines) and the field.
template <int D>
void check_particles(const ParticleSetOf<D>& s, const Parameters& p, const std::string& file);

// The largest speed a particle may start with [m/s]: no flow of this field comes near it (the
// sound speed of water is 1,500 m/s, the P-wave speed of intact rock about 6,000 m/s), and
// the stable step of eq. 2.108 would be meaningless beyond it.
constexpr double kMaxInitialSpeed = 1.0e4;

// Refuses a velocity above kMaxInitialSpeed, naming `file`, the line of the particle (its
// index + header_lines + 1) and the field.
template <int D>
void check_speeds(const ParticleSetOf<D>& s, const std::string& file, int header_lines);

}  // namespace sph::model
