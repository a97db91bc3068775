#include "sph/io/state_file.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include "sph/io/atomic_file.h"
#include "sph/io/records.h"
#include "sph/particles/fields.h"

namespace sph::io {

// The columns are the registry's state-file columns of the mode (particles/fields.h): 3D adds
// z, vz, nz and z0 after their y siblings.

template <int D>
void write_state(const std::string& path, const ParticleSetOf<D>& s, Mode mode,
                 const StateHeader& header, const std::string& provenance) {
  AtomicFile f(path);
  std::ostream& os = f.stream();
  // All significant digits: a restart must continue from exactly the state that was saved.
  os << std::setprecision(std::numeric_limits<double>::max_digits10);
  os << "# " << provenance << "\n";
  char time_text[32];
  std::snprintf(time_text, sizeof time_text, "%.12g", header.time);
  os << "# state: step " << header.step << " time " << time_text << " mode "
     << mode_family(mode) << "=" << mode_value(mode) << " particles " << s.size() << "\n";
  if (!header.sources.empty()) os << "# from: " << digest_text(header.sources) << "\n";
  if (header.kinetic_peak > 0) {
    char peak[40];
    std::snprintf(peak, sizeof peak, "%.17g", header.kinetic_peak);
    os << "# run: kinetic_peak " << peak << "\n";
  }
  auto cols = columns_of<D>(mode, kStateFile);
  // The solid scheme's end-of-step acceleration, when it has one (checkpoints, RESTART.DAT).
  const bool with_a = static_cast<int>(s.a.size()) == s.size() && s.size() > 0;
  const char* acc_names[] = {"ax", "ay", "az"};
  os << "# columns:";
  for (const auto* c : cols) os << ' ' << c->name;
  if (with_a)
    for (int d = 0; d < D; ++d) os << ' ' << acc_names[d];
  os << "\n";
  for (int i = 0; i < s.size(); ++i) {
    for (std::size_t k = 0; k < cols.size(); ++k) os << (k ? " " : "") << cols[k]->get(s, i);
    if (with_a)
      for (int d = 0; d < D; ++d) os << ' ' << s.a[i][d];
    os << "\n";
  }
  f.commit();
}

template <int D>
ParticleSetOf<D> read_state(const std::string& path, Mode mode, long expected_count,
                            StateHeader& header, bool allow_fewer) {
  RecordFile file(path, true);
  std::vector<std::string> names;
  std::vector<const Record*> rows;
  bool have_state = false;
  for (const Record& r : file.records()) {
    if (r.tokens.empty()) {
      std::istringstream in(r.comment);
      std::string word;
      in >> word;
      if (word == "columns:") {
        std::string n;
        while (in >> n) names.push_back(n);
      } else if (word == "state:") {
        std::string w, modestr;
        in >> w >> header.step >> w >> header.time >> w >> modestr;
        if (!in) file.fail(r, "state", "malformed state header");
        std::string expect = std::string(mode_family(mode)) + "=" + std::to_string(mode_value(mode));
        if (modestr != expect)
          file.fail(r, "mode", "state file is for " + modestr + " but 2.dat says " + expect);
        have_state = true;
      } else if (word == "from:") {
        header.sources = parse_digests(r.comment.substr(r.comment.find("from:") + 5), path, r.line);
      } else if (word == "run:") {
        std::string key;
        double value = 0.0;
        if (!(in >> key >> value) || key != "kinetic_peak" || !std::isfinite(value) || value < 0)
          file.fail(r, "run", "expected '# run: kinetic_peak E' with E >= 0 [J]");
        header.kinetic_peak = value;
      }
      continue;
    }
    rows.push_back(&r);
  }
  if (!have_state) throw InputError({path, 0, "state"}, "missing '# state:' header line");
  if (names.empty()) throw InputError({path, 0, "columns"}, "missing '# columns:' header line");
  header.first_row_line = rows.empty() ? 0 : rows.front()->line;
  const long count = static_cast<long>(rows.size());
  if (count != expected_count && !(allow_fewer && count < expected_count))
    throw InputError({path, 0, "N"}, "holds " + std::to_string(count) +
                                         " particles but 2.dat says N = " +
                                         std::to_string(expected_count));
  ParticleSetOf<D> s;
  const int n = static_cast<int>(rows.size());
  s.resize_geometry(n);
  s.allocate_state(mode);
  std::map<std::string, int> where;
  for (std::size_t k = 0; k < names.size(); ++k) where[names[k]] = static_cast<int>(k);
  auto cols = columns_of<D>(mode, kStateFile);
  if (D == 2 && where.count("z"))
    throw InputError({path, 0, "z"}, "a 3D state file (it has a z column), but 2.dat says NDIM 2");
  for (const FieldColumn<D>* c : cols)
    if (!where.count(c->name))
      throw InputError({path, 0, c->name},
                       std::string(c->name) == "z"
                           ? std::string("column missing: a 2D state file, but 2.dat says NDIM 3")
                           : std::string("column missing (needed for this mode)"));
  const char* acc_names[] = {"ax", "ay", "az"};
  bool with_a = true;
  for (int d = 0; d < D; ++d) with_a = with_a && where.count(acc_names[d]);
  if (with_a) s.a.assign(n, Vec<D>{});
  for (int i = 0; i < n; ++i) {
    const Record& r = *rows[i];
    if (r.tokens.size() != names.size())
      file.fail(r, "", "expected " + std::to_string(names.size()) + " fields, found " +
                           std::to_string(r.tokens.size()));
    for (const FieldColumn<D>* c : cols) c->set(s, i, file.number(r, where[c->name], c->name));
    if (with_a)
      for (int d = 0; d < D; ++d) s.a[i][d] = file.number(r, where[acc_names[d]], acc_names[d]);
    if (!allow_fewer && s.id[i] != i + 1) file.fail(r, "id", "ids must run 1, 2, ... in order");
    if (allow_fewer && (s.id[i] < 1 || s.id[i] > expected_count || (i > 0 && s.id[i] <= s.id[i - 1])))
      file.fail(r, "id", "ids must increase and lie in 1 .. N (particles that left are missing)");
    if (!(s.m[i] > 0)) file.fail(r, "m", "mass must be positive");
    if (!(s.rho[i] > 0)) file.fail(r, "rho", "density must be positive");
    if (s.pnbf[i] < 0 || s.pnbf[i] > largest_dof<D>())
      file.fail(r, "pnbf", D == 3 ? "must be 0, 1, 2, 3 or 4" : "must be 0, 1, 2 or 3");
  }
  return s;
}

template void write_state(const std::string&, const ParticleSetOf<2>&, Mode, const StateHeader&,
                          const std::string&);
template void write_state(const std::string&, const ParticleSetOf<3>&, Mode, const StateHeader&,
                          const std::string&);
template ParticleSetOf<2> read_state<2>(const std::string&, Mode, long, StateHeader&, bool);
template ParticleSetOf<3> read_state<3>(const std::string&, Mode, long, StateHeader&, bool);

}  // namespace sph::io
