#pragma once
// A cheap check of the particle arrangement, run at every output frame of the solid modes: the
// fraction of material particles with a neighbour closer than half the initial spacing. A
// lattice deformed by a smooth flow keeps it at 0 (every validated solid scene: 0 %, at most
// 0.5 % in the column collapse); the tensile instability pairs particles up, and the elastic
// shear box without artificial stress reached 16 % by gamma = 0.2 while its stress went 74 %
// wrong by gamma = 1 and the run ended normally. Fluids are left out: a splash brings water
// particles that close legitimately (10-24 % in the dam break and Ritter runs); every mode,
// fluids included, has the speed check of run/energy_speed.h.
#include "sph/core/vec2.h"
#include "sph/particles/particle_set.h"

namespace sph::run {

struct Pairing {
  int material = 0;      // material particles
  int paired = 0;        // those with a neighbour closer than 0.5 dx
  Vec2 centre;           // mean position of the paired ones (where it happens)
  double fraction() const { return material ? double(paired) / material : 0.0; }
};

Pairing particle_pairing(const ParticleSet& s, double dx);

// The fraction above which a run warns (and stops with STOPWARN 1).
constexpr double kPairingWarnFraction = 0.02;

}  // namespace sph::run
