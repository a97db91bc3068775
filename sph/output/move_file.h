#pragma once
// MOVE.MGF, the particle snapshots (book 3.2.3, "Move"): a provenance line, one
//   # columns: id pmat x[m] y[m] vx[m/s] vy[m/s] p[Pa] rho[kg/m3] ...
// line, then per snapshot '# frame K step N time T' and one line per particle; frames are
// separated by two blank lines so that gnuplot's `index K` picks frame K. The hydrodynamic
// modes add the free-surface flag; a 3D run writes x y z and vx vy vz; the elasto-plastic modes write p as the mean pressure
// -(sxx + syy + szz)/3 and add the stress and the plastic strain.
#include <string>

#include "sph/io/atomic_file.h"
#include "sph/config/mode.h"
#include "sph/particles/particle_set.h"

namespace sph::output {

class MoveFile {
 public:
  // resume_step >= 0: continue the file at `path` from that step (an earlier run's frames
  // before it are kept, numbering goes on; output/resume.h).
  // dimension 3 adds z and vz after their y siblings.
  MoveFile(const std::string& path, Mode mode, const std::string& provenance,
           long resume_step = -1, int dimension = 2);
  template <int D>
  void write_frame(const ParticleSetOf<D>& s, long step, double time);
  // Appends a closing note (e.g. why the run stopped) and renames the file into place.
  void commit(const std::string& note = "");
  // The rows so far at the file's name, the run going on (a checkpoint).
  void publish() { file_.publish(); }
  int frames() const { return frames_; }

 private:
  io::AtomicFile file_;
  Mode mode_;
  int frames_ = 0;
};

}  // namespace sph::output
