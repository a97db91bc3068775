#pragma once
// The state file: FC.DAT (written by fc) and the restart file (written by dlsph at the end of
// a run) share one self-describing format: a header with step and time, a "# columns:" line,
// and one particle a line. Only the fields the mode holds are written.
#include <string>

#include <vector>

#include "sph/config/mode.h"
#include "sph/io/file_digest.h"
#include "sph/particles/particle_set.h"

namespace sph::io {

struct StateHeader {
  long step = 0;
  double time = 0.0;
  // The peak kinetic energy of the material so far [J, per metre in 2D] (KESTOP, the at-rest
  // stop): a resumed run stops where an unbroken one would. 0: not recorded.
  double kinetic_peak = 0.0;
  // What the state was made from ('# from:', sph/io/file_digest.h): fc records 1.dat and
  // 2.dat, and dlsph carries the record into its checkpoints and restart files.
  std::vector<FileDigest> sources;
  // Read back: the file line of the first particle (for messages naming a particle's line).
  int first_row_line = 0;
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
