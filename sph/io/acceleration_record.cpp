#include "sph/io/acceleration_record.h"

#include "sph/io/records.h"

namespace sph::io {

AccelerationRecord read_acceleration_record(const std::string& path, double scale) {
  RecordFile file(path);
  AccelerationRecord rec;
  for (const Record& r : file.records()) {
    if (r.tokens.size() != 2) file.fail(r, "row", "expected 't a': time [s] and acceleration");
    const double t = file.number(r, 0, "t");
    const double a = file.number(r, 1, "a");
    if (t < 0) file.fail(r, "t", "must not be negative");
    if (!rec.t.empty() && !(t > rec.t.back()))
      file.fail(r, "t", "times must increase (the row before is at " + std::to_string(rec.t.back()) + " s)");
    rec.t.push_back(t);
    rec.a.push_back(a * scale);
  }
  if (rec.t.size() < 2) throw InputError({path, 0, "row"}, "a record needs at least two rows");
  return rec;
}

}  // namespace sph::io
