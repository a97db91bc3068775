#include "sph/output/force_file.h"

#include <cstdio>

#include "sph/output/resume.h"

namespace sph::output {

ForceFile::ForceFile(const std::string& path, const std::vector<std::string>& gauges,
                     const std::string& provenance, long resume_step, int dimension)
    : file_(path) {
  const std::string columns = dimension == 3 ? "# columns: step time[s] gauge fx[N] fy[N] fz[N]"
                                             : "# columns: step time[s] gauge fx[N/m] fy[N/m]";
  std::ostream& os = file_.stream();
  if (resume_step >= 0) {
    copy_before_step(path, columns, resume_step, os);
    return;
  }
  os << "# " << provenance << "\n" << columns << "\n";
  for (std::size_t k = 0; k < gauges.size(); ++k) os << "# gauge " << k + 1 << " " << gauges[k] << "\n";
}

template <class V>
void ForceFile::write_rows(long step, double time, const std::vector<V>& force) {
  char buf[200];
  for (std::size_t k = 0; k < force.size(); ++k) {
    int len = std::snprintf(buf, sizeof buf, "%ld %.8g %zu", step, time, k + 1);
    for (int c = 0; c < V::kDim; ++c)
      len += std::snprintf(buf + len, sizeof buf - len, " %.8g", force[k][c]);
    buf[len++] = '\n';
    file_.stream().write(buf, len);
  }
}

void ForceFile::write(long step, double time, const std::vector<Vec2>& force) {
  write_rows(step, time, force);
}

void ForceFile::write(long step, double time, const std::vector<Vec3>& force) {
  write_rows(step, time, force);
}

void ForceFile::commit(const std::string& note) {
  if (!note.empty()) file_.stream() << "# " << note << "\n";
  file_.commit();
}

}  // namespace sph::output
