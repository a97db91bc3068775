#pragma once
// FORCE.DAT, the force the material exerts on each named wall segment, per metre of width:
//   # columns: step time[s] gauge fx[N/m] fy[N/m]
// with one '# gauge K NAME' line per gauge and one row per gauge per output step; the force
// of a row is its mean over the output interval that ends at that step (the run driver
// averages the steps). A 3D run writes the whole force, fx[N] fy[N] fz[N] (z up).
#include <string>
#include <vector>

#include "sph/core/vec.h"
#include "sph/io/atomic_file.h"

namespace sph::output {

class ForceFile {
 public:
  // resume_step >= 0: continue the file at `path` from that step (output/resume.h).
  ForceFile(const std::string& path, const std::vector<std::string>& gauges,
            const std::string& provenance, long resume_step = -1, int dimension = 2);
  void write(long step, double time, const std::vector<Vec2>& force);
  void write(long step, double time, const std::vector<Vec3>& force);
  void commit(const std::string& note = "");
  // The rows so far at the file's name, the run going on (a checkpoint).
  void publish() { file_.publish(); }

 private:
  template <class V>
  void write_rows(long step, double time, const std::vector<V>& force);
  io::AtomicFile file_;
};

}  // namespace sph::output
