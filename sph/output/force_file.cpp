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

void ForceFile::write(long step, double time, const std::vector<Vec2>& force) {
  char buf[160];
  for (std::size_t k = 0; k < force.size(); ++k) {
    const int len = std::snprintf(buf, sizeof buf, "%ld %.8g %zu %.8g %.8g\n", step, time, k + 1,
                                  force[k].x, force[k].y);
    file_.stream().write(buf, len);
  }
}

void ForceFile::write(long step, double time, const std::vector<Vec3>& force) {
  char buf[200];
  for (std::size_t k = 0; k < force.size(); ++k) {
    const int len = std::snprintf(buf, sizeof buf, "%ld %.8g %zu %.8g %.8g %.8g\n", step, time, k + 1,
                                  force[k].x, force[k].y, force[k].z);
    file_.stream().write(buf, len);
  }
}

void ForceFile::commit(const std::string& note) {
  if (!note.empty()) file_.stream() << "# " << note << "\n";
  file_.commit();
}

}  // namespace sph::output
