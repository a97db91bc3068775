#include "sph/output/step_file.h"

#include <cstdio>

#include "sph/output/resume.h"

namespace sph::output {

StepFile::StepFile(const std::string& path, Mode mode, const std::vector<Track>& tracks,
                   std::vector<int> index, const std::string& provenance, long resume_step,
                   int dimension)
    : file_(path), mode_(mode), index_(std::move(index)) {
  std::string columns =
      dimension == 3
          ? "# columns: step time[s] id x[m] y[m] z[m] ux[m] uy[m] uz[m] vx[m/s] vy[m/s] vz[m/s] v[m/s] p[Pa]"
          : "# columns: step time[s] id x[m] y[m] ux[m] uy[m] vx[m/s] vy[m/s] v[m/s] p[Pa]";
  if (mode_has_stress(mode))
    columns += dimension == 3
                   ? " sxx[Pa] syy[Pa] szz[Pa] sxy[Pa] sxz[Pa] syz[Pa] exx[-] eyy[-] ezz[-] exy[-] exz[-] eyz[-] epsp[-]"
                   : " sxx[Pa] syy[Pa] szz[Pa] sxy[Pa] exx[-] eyy[-] exy[-] epsp[-]";
  std::ostream& os = file_.stream();
  if (resume_step >= 0) {
    copy_before_step(path, columns, resume_step, os);
    return;
  }
  os << "# " << provenance << "\n" << columns << "\n";
  for (const Track& t : tracks) os << "# track " << t.id << " " << t.label << "\n";
}

template <int D>
void StepFile::write(const ParticleSetOf<D>& s, long step, double time) {
  std::ostream& os = file_.stream();
  char buf[400];
  for (int i : index_) {
    if (i < 0) continue;
    const Vec<D> u = s.x[i] - s.x0[i];
    double p = 0.0;
    if (s.has_pressure()) p = s.p[i];
    else if (s.has_stress())
      p = -(s.stress.sxx[i] + s.stress.syy[i] + s.stress.szz[i]) / 3.0;
    const StressFields& t = s.stress;
    int len;
    if constexpr (D == 3) {
      len = std::snprintf(
          buf, sizeof buf, "%ld %.8g %d %.8g %.8g %.8g %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g",
          step, time, s.id[i], s.x[i].x, s.x[i].y, s.x[i].z, u.x, u.y, u.z, s.v[i].x, s.v[i].y,
          s.v[i].z, norm(s.v[i]), p);
      os.write(buf, len);
      if (s.has_stress()) {
        len = std::snprintf(buf, sizeof buf,
                            " %.8g %.8g %.8g %.8g %.8g %.8g %.8g %.8g %.8g %.8g %.8g %.8g %.6g",
                            t.sxx[i], t.syy[i], t.szz[i], t.sxy[i], t.sxz[i], t.syz[i], t.exx[i],
                            t.eyy[i], t.ezz[i], t.exy[i], t.exz[i], t.eyz[i],
                            t.plastic_strain[i]);
        os.write(buf, len);
      }
    } else {
      len = std::snprintf(buf, sizeof buf, "%ld %.8g %d %.8g %.8g %.6g %.6g %.6g %.6g %.6g %.6g",
                          step, time, s.id[i], s.x[i].x, s.x[i].y, u.x, u.y, s.v[i].x, s.v[i].y,
                          norm(s.v[i]), p);
      os.write(buf, len);
      if (s.has_stress()) {
        len = std::snprintf(buf, sizeof buf, " %.8g %.8g %.8g %.8g %.8g %.8g %.8g %.6g", t.sxx[i],
                            t.syy[i], t.szz[i], t.sxy[i], t.exx[i], t.eyy[i], t.exy[i],
                            t.plastic_strain[i]);
        os.write(buf, len);
      }
    }
    os << "\n";
  }
}

template void StepFile::write(const ParticleSetOf<2>&, long, double);
template void StepFile::write(const ParticleSetOf<3>&, long, double);

void StepFile::commit(const std::string& note) {
  if (!note.empty()) file_.stream() << "# " << note << "\n";
  file_.commit();
}

}  // namespace sph::output
