#include "sph/io/particles_file.h"

#include <cmath>
#include <iomanip>

#include "sph/io/atomic_file.h"
#include "sph/io/records.h"

namespace sph::io {

namespace {

template <int D>
const char* columns_of() {
  return D == 2 ? "id x[m] y[m] vx[m/s] vy[m/s] pmat pnbf layer nx ny gauge"
                : "id x[m] y[m] z[m] vx[m/s] vy[m/s] vz[m/s] pmat pnbf layer nx ny nz gauge";
}

template <int D>
void put(std::ostream& os, const Vec<D>& a) {
  for (int c = 0; c < D; ++c) os << ' ' << a[c];
}

}  // namespace

template <int D>
void write_particles(const std::string& path, const ParticleSetOf<D>& s,
                     const std::string& provenance, const std::string& from) {
  AtomicFile f(path);
  std::ostream& os = f.stream();
  os << "# " << provenance << "\n";
  os << "# columns: " << columns_of<D>() << "\n";
  os << std::setprecision(10);
  for (int i = 0; i < s.size(); ++i) {
    os << s.id[i];
    put<D>(os, s.x[i]);
    put<D>(os, s.v[i]);
    os << ' ' << s.pmat[i] << ' ' << s.pnbf[i] << ' ' << s.layer[i];
    put<D>(os, s.normal[i]);
    os << ' ' << s.gauge[i] << '\n';
  }
  if (!from.empty()) os << "# from: " << from << "\n";
  f.commit();
}

template <int D>
ParticleSetOf<D> read_particles(const std::string& path) {
  RecordFile file(path);
  ParticleSetOf<D> s;
  const auto& recs = file.records();
  s.resize_geometry(static_cast<int>(recs.size()));
  const std::size_t fields = D == 2 ? 11 : 14;
  const char* axes[3] = {"x", "y", "z"};
  const char* vaxes[3] = {"vx", "vy", "vz"};
  const char* naxes[3] = {"nx", "ny", "nz"};
  int i = 0;
  for (const Record& r : recs) {
    if (r.tokens.size() != fields) {
      std::string why = "expected " + std::to_string(fields) + " fields (" + columns_of<D>() +
                        "), found " + std::to_string(r.tokens.size());
      if (D == 2 && r.tokens.size() == 14) why += ": a 3D 1.dat, but 2.dat says NDIM 2";
      if (D == 3 && r.tokens.size() == 11) why += ": a 2D 1.dat, but 2.dat says NDIM 3";
      file.fail(r, "", why);
    }
    long id = file.integer(r, 0, "id");
    if (id != i + 1)
      file.fail(r, "id", "ids must run 1, 2, ... in order; expected " + std::to_string(i + 1) +
                             ", found " + std::to_string(id));
    s.id[i] = static_cast<int>(id);
    int col = 1;
    for (int c = 0; c < D; ++c) s.x[i][c] = file.number(r, col++, axes[c]);
    for (int c = 0; c < D; ++c) s.v[i][c] = file.number(r, col++, vaxes[c]);
    long pmat = file.integer(r, col++, "pmat");
    if (pmat < 0) file.fail(r, "pmat", "material must be 0 (boundary) or a positive id");
    long pnbf = file.integer(r, col++, "pnbf");
    if (pnbf < 0 || pnbf > largest_dof<D>())
      file.fail(r, "pnbf", D == 3 ? "must be 0 (free), 1 (x), 2 (z), 3 (all) or 4 (y alone)"
                                  : "must be 0 (free), 1 (x), 2 (y) or 3 (both)");
    long layer = file.integer(r, col++, "layer");
    if (layer < 0) file.fail(r, "layer", "must not be negative");
    s.pmat[i] = static_cast<int>(pmat);
    s.pnbf[i] = static_cast<int>(pnbf);
    s.layer[i] = static_cast<int>(layer);
    for (int c = 0; c < D; ++c) s.normal[i][c] = file.number(r, col++, naxes[c]);
    if (pmat == 0 && std::abs(norm(s.normal[i]) - 1.0) > 1e-3)
      file.fail(r, "nx", "a boundary particle needs a unit wall normal");
    long gauge = file.integer(r, col++, "gauge");
    if (gauge < 0) file.fail(r, "gauge", "must be 0 (none) or a gauge index");
    if (gauge > 0 && pmat != 0) file.fail(r, "gauge", "only boundary particles carry a gauge");
    s.gauge[i] = static_cast<int>(gauge);
    ++i;
  }
  if (s.size() == 0) throw InputError({path, 0, ""}, "no particles");
  return s;
}

template void write_particles(const std::string&, const ParticleSetOf<2>&, const std::string&,
                              const std::string&);
template void write_particles(const std::string&, const ParticleSetOf<3>&, const std::string&,
                              const std::string&);
template ParticleSetOf<2> read_particles<2>(const std::string&);
template ParticleSetOf<3> read_particles<3>(const std::string&);

}  // namespace sph::io
