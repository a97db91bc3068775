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
void check_particles(const ParticleSet& s, const Parameters& p, const std::string& file);

}  // namespace sph::model
