#pragma once
// The state file: FC.DAT (written by fc) and the restart file (written by dlsph at the end of
// a run) share one self-describing format: a header with step and time, a "# columns:" line,
// and one particle a line. Only the fields the mode holds are written.
#include <string>

#include "sph/config/mode.h"
#include "sph/particles/particle_set.h"

namespace sph::io {

struct StateHeader {
  long step = 0;
  double time = 0.0;
  // The peak kinetic energy of the material so far [J, per metre in 2D] (KESTOP, the at-rest
  // stop): a resumed run stops where an unbroken one would. 0: not recorded.
  double kinetic_peak = 0.0;
};

template <int D>
void write_state(const std::string& path, const ParticleSetOf<D>& s, Mode mode,
                 const StateHeader& header, const std::string& provenance);
// Reads a state file for a run of `mode` with `expected_count` particles (from 2.dat); with
// `allow_fewer` (a run with an outflow) it may hold fewer, some having left the domain.
// D = 3 reads the z columns; a file of the other dimension is refused with the reason.
template <int D = 2>
ParticleSetOf<D> read_state(const std::string& path, Mode mode, long expected_count,
                            StateHeader& header, bool allow_fewer = false);

}  // namespace sph::io
