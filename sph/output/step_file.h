#pragma once
// STEP.DAT, the time histories of the tracked particles (book Fig. 3.22):
//   # columns: step time[s] id x[m] y[m] ux[m] uy[m] vx[m/s] vy[m/s] v[m/s] p[Pa] ...
// one row per tracked particle per output step; ux, uy are displacements from the start.
// The elasto-plastic modes add sxx syy szz sxy [Pa], exx eyy exy (total strain) and epsp.
#include <string>
#include <vector>

#include "sph/io/atomic_file.h"
#include "sph/config/parameters.h"
#include "sph/particles/particle_set.h"

namespace sph::output {

class StepFile {
 public:
  // `index` maps each track to its particle index in the set.
  // resume_step >= 0: continue the file at `path` from that step (output/resume.h).
  StepFile(const std::string& path, Mode mode, const std::vector<Track>& tracks,
           std::vector<int> index, const std::string& provenance, long resume_step = -1,
           int dimension = 2);
  // 3D: x y z, ux uy uz, vx vy vz (no stress columns: a 3D run is a water run).
  template <int D>
  void write(const ParticleSetOf<D>& s, long step, double time);
  // After particles left the set (outflow): the new index of each track, -1 when its particle
  // is gone (its rows stop).
  void reindex(const std::vector<int>& index) { index_ = index; }
  void commit(const std::string& note = "");
  // The rows so far at the file's name, the run going on (a checkpoint).
  void publish() { file_.publish(); }

 private:
  io::AtomicFile file_;
  Mode mode_;
  std::vector<int> index_;
};

}  // namespace sph::output
