#include "sph/output/move_file.h"

#include <cstdio>

#include "sph/output/resume.h"

namespace sph::output {

MoveFile::MoveFile(const std::string& path, Mode mode, const std::string& provenance,
                   long resume_step, int dimension)
    : file_(path), mode_(mode) {
  std::string columns = dimension == 3
                            ? "# columns: id pmat x[m] y[m] z[m] vx[m/s] vy[m/s] vz[m/s] p[Pa] rho[kg/m3]"
                            : "# columns: id pmat x[m] y[m] vx[m/s] vy[m/s] p[Pa] rho[kg/m3]";
  // A mode with a pressure writes it with the free-surface flag; a mode with a stress writes
  // the stress (the EP modes put the mean stress in p). The soil-water mode has both: p is the
  // water pressure (interpolated at the soil particles: the pore pressure) and the stress the
  // soil's effective stress.
  if (mode_has_pressure(mode)) columns += " free[-]";
  if (mode_has_stress(mode))
    columns += dimension == 3 ? " sxx[Pa] syy[Pa] szz[Pa] sxy[Pa] sxz[Pa] syz[Pa] epsp[-]"
                              : " sxx[Pa] syy[Pa] szz[Pa] sxy[Pa] epsp[-]";
  // The soil-water mode adds the excess pore pressure (physics/excess_pore_pressure.h).
  if (mode == Mode::SoilWater) columns += " pex[Pa]";
  std::ostream& os = file_.stream();
  if (resume_step >= 0) {
    frames_ = copy_before_step(path, columns, resume_step, os);
    return;
  }
  os << "# " << provenance << "\n" << columns << "\n";
}

template <int D>
void MoveFile::write_frame(const ParticleSetOf<D>& s, long step, double time) {
  std::ostream& os = file_.stream();
  if (frames_ > 0) os << "\n\n";
  os << "# frame " << frames_ << " step " << step << " time " << time << "\n";
  char buf[320];
  const bool pressure = mode_has_pressure(mode_), stress = mode_has_stress(mode_);
  const StressFields& t = s.stress;
  for (int i = 0; i < s.size(); ++i) {
    int len;
    // id pmat x v, then p rho: the pressure of a mode that has one, else the mean stress.
    const double pm = pressure ? s.p[i] : -(t.sxx[i] + t.syy[i] + t.szz[i]) / 3.0;
    if constexpr (D == 3)
      len = std::snprintf(buf, sizeof buf, "%d %d %.7g %.7g %.7g %.6g %.6g %.6g %.6g %.6g", s.id[i],
                          s.pmat[i], s.x[i].x, s.x[i].y, s.x[i].z, s.v[i].x, s.v[i].y, s.v[i].z,
                          pm, s.rho[i]);
    else
      len = std::snprintf(buf, sizeof buf, "%d %d %.7g %.7g %.6g %.6g %.6g %.6g", s.id[i],
                          s.pmat[i], s.x[i].x, s.x[i].y, s.v[i].x, s.v[i].y, pm, s.rho[i]);
    os.write(buf, len);
    if (pressure) {
      len = std::snprintf(buf, sizeof buf, " %d", int(s.free_surface[i]));
      os.write(buf, len);
    }
    if (stress) {
      if constexpr (D == 3)
        len = std::snprintf(buf, sizeof buf, " %.6g %.6g %.6g %.6g %.6g %.6g %.6g", t.sxx[i],
                            t.syy[i], t.szz[i], t.sxy[i], t.sxz[i], t.syz[i], t.plastic_strain[i]);
      else
        len = std::snprintf(buf, sizeof buf, " %.6g %.6g %.6g %.6g %.6g", t.sxx[i], t.syy[i],
                            t.szz[i], t.sxy[i], t.plastic_strain[i]);
      os.write(buf, len);
    }
    if (!s.pex.empty()) {
      len = std::snprintf(buf, sizeof buf, " %.6g", s.pex[i]);
      os.write(buf, len);
    }
    os.put('\n');
  }
  ++frames_;
}

template void MoveFile::write_frame(const ParticleSetOf<2>&, long, double);
template void MoveFile::write_frame(const ParticleSetOf<3>&, long, double);

void MoveFile::commit(const std::string& note) {
  if (!note.empty()) file_.stream() << "# " << note << "\n";
  file_.commit();
}

}  // namespace sph::output
