#include "sph/output/move_file.h"

#include <cstdio>

#include "sph/output/resume.h"
#include "sph/particles/fields.h"

namespace sph::output {

MoveFile::MoveFile(const std::string& path, Mode mode, const std::string& provenance,
                   long resume_step, int dimension)
    : file_(path), mode_(mode) {
  // The columns are the registry's MOVE.MGF columns of the mode: id pmat x v, p (the pressure
  // of a mode that has one, else the mean stress) and rho; the free-surface flag with a
  // pressure; the stress and the plastic strain with a stress (the soil-water mode has both:
  // p is the water pressure, interpolated at the soil particles, the stress the soil's
  // effective stress); the excess pore pressure in the soil-water mode.
  const std::string columns = "# columns:" + column_labels(mode, kMoveFile, dimension);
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
  const RowFormat<D> row(columns_of<D>(mode_, kMoveFile), &FieldColumn<D>::move_digits);
  char buf[640];
  for (int i = 0; i < s.size(); ++i) {
    int len = row.write(buf, sizeof buf - 1, s, i);
    buf[len++] = '\n';
    os.write(buf, len);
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
