#include "sph/output/step_file.h"

#include <cstdio>

#include "sph/output/resume.h"
#include "sph/particles/fields.h"

namespace sph::output {

StepFile::StepFile(const std::string& path, Mode mode, const std::vector<Track>& tracks,
                   std::vector<int> index, const std::string& provenance, long resume_step,
                   int dimension)
    : file_(path), mode_(mode), index_(std::move(index)) {
  // The registry's STEP.DAT columns: position, displacement, velocity and speed, the reported
  // pressure (mean stress in the solid modes), and with a stress its components, the strain
  // and the plastic strain.
  const std::string columns = "# columns: step time[s]" + column_labels(mode, kStepFile, dimension);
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
  const RowFormat<D> row(columns_of<D>(mode_, kStepFile), &FieldColumn<D>::step_digits);
  char buf[800];
  for (int i : index_) {
    if (i < 0) continue;
    int len = std::snprintf(buf, sizeof buf, "%ld %.8g ", step, time);
    len += row.write(buf + len, sizeof buf - len - 1, s, i);
    buf[len++] = '\n';
    os.write(buf, len);
  }
}

template void StepFile::write(const ParticleSetOf<2>&, long, double);
template void StepFile::write(const ParticleSetOf<3>&, long, double);

void StepFile::commit(const std::string& note) {
  if (!note.empty()) file_.stream() << "# " << note << "\n";
  file_.commit();
}

}  // namespace sph::output
