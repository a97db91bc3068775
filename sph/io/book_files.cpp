#include "sph/io/book_files.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <boost/filesystem.hpp>

#include "sph/core/parse_number.h"
#include "sph/geometry/lattice_spacing.h"
#include "sph/io/particles_file.h"
#include "sph/io/records.h"

namespace sph::io {

namespace {

// A record's tokens with the commas of a list-directed record taken as separators.
std::vector<std::string> split_commas(const std::vector<std::string>& tokens) {
  std::vector<std::string> out;
  for (const std::string& t : tokens) {
    std::size_t a = 0;
    while (a <= t.size()) {
      const std::size_t b = std::min(t.find(',', a), t.size());
      if (b > a) out.push_back(t.substr(a, b - a));
      a = b + 1;
    }
  }
  return out;
}

bool is_number(const std::string& t) {
  double v = 0.0;
  return parse_double(t, v);
}

struct BookValue {
  const char* field;
  const char* what;
};

// The values of the book's 2.dat, in order (book 3.2.2 and Fig. 3.19).
const BookValue kBookValues[] = {
    {"N", "particle count"},          {"NNB", "mode (1 water, 2 Bingham soil)"},
    {"RHO", "density [kg/m3]"},       {"ETA", "viscosity [Pa s]"},
    {"GX", "horizontal acceleration [m/s2]"}, {"GY", "vertical acceleration [m/s2]"},
    {"NSTEP", "total steps"},         {"DT", "time interval [s]"},
    {"NOUT", "file output interval [steps]"}, {"NSCREEN", "screen output interval [steps]"},
    {"COHESION", "cohesion [Pa] (mode 2)"},  {"PHI", "friction angle [deg] (mode 2)"}};

}  // namespace

bool is_book_parameters(const std::string& path) {
  RecordFile file(path);
  if (file.records().empty()) return false;
  const auto t = split_commas(file.records().front().tokens);
  return t.size() == 1 || (t.size() >= 2 && is_number(t[1]));
}

Parameters read_book_parameters(const std::string& path, double* off_lattice) {
  RecordFile file(path);
  struct Value { std::string text; int line; };
  std::vector<Value> values;
  for (const Record& r : file.records())
    for (const std::string& t : split_commas(r.tokens)) values.push_back({t, r.line});
  const int last = file.records().empty() ? 0 : file.records().back().line;
  auto need = [&](std::size_t k) -> const Value& {
    if (k >= values.size())
      throw InputError({path, last, kBookValues[k].field},
                       "the book's 2.dat holds " + std::string(k < 10 ? "10" : "12") +
                           " values (N, mode, density, viscosity, gx, gy, total steps, time "
                           "interval, file output interval, screen output interval" +
                           (k < 10 ? "" : ", and in mode 2 cohesion and friction angle") +
                           "); this one ends before value " + std::to_string(k + 1) + ", the " +
                           kBookValues[k].what);
    return values[k];
  };
  auto real = [&](std::size_t k) {
    const Value& v = need(k);
    double x = 0.0;
    if (!parse_double(v.text, x))
      throw InputError({path, v.line, kBookValues[k].field},
                       "'" + v.text + "' is not a number (value " + std::to_string(k + 1) +
                           ", the " + kBookValues[k].what + ")");
    if (!std::isfinite(x))
      throw InputError({path, v.line, kBookValues[k].field}, "must be finite");
    return x;
  };
  auto integer = [&](std::size_t k) {
    const double x = real(k);
    if (x != std::floor(x) || std::abs(x) > 9e15)
      throw InputError({path, need(k).line, kBookValues[k].field},
                       "'" + need(k).text + "' is not an integer (the " + kBookValues[k].what + ")");
    return static_cast<long>(x);
  };
  Parameters p;
  p.book_layout = true;
  p.particle_count = integer(0);
  if (p.particle_count <= 0)
    throw InputError({path, need(0).line, "N"}, "particle count must be positive");
  const long mode = integer(1);
  if (mode == 1) p.mode = Mode::Water;
  else if (mode == 2) p.mode = Mode::Bingham;
  else
    throw InputError({path, need(1).line, "NNB"},
                     "the book's 2.dat has mode 1 (water) or 2 (Bingham soil), not " +
                         std::to_string(mode) +
                         "; the elasto-plastic modes need the project's 2.dat (docs/formats.md)");
  p.density = real(2);
  p.viscosity = real(3);
  p.gx = real(4);
  p.gy = real(5);
  p.steps = integer(6);
  p.dt = real(7);
  p.output_every = integer(8);
  p.screen_every = integer(9);
  std::size_t used = 10;
  if (p.mode == Mode::Bingham) {
    if (values.size() < 12)
      throw InputError({path, last, "COHESION"},
                       "mode 2 (Bingham soil) needs its yield stress, for which the book's "
                       "Parameters window has no box: give cohesion [Pa] and friction angle "
                       "[deg] as values 11 and 12");
    p.cohesion = real(10);
    p.friction_angle = real(11);
    used = 12;
  }
  if (values.size() > used)
    throw InputError({path, values[used].line, ""},
                     "value " + std::to_string(used + 1) + " ('" + values[used].text +
                         "') after the " + std::to_string(used) + " values of the book's 2.dat");

  // What the book's 2.dat leaves out, from the 1.dat beside it.
  const std::string particles =
      (boost::filesystem::path(path).parent_path() / "1.dat").string();
  if (!boost::filesystem::exists(particles))
    throw InputError({path, 0, "DX"},
                     "a 2.dat in the book's layout has no spacing; it is derived from the 1.dat "
                     "beside it, and there is none (" + particles + ")");
  int accelerations = 0;
  const ParticleSet s = is_book_particles(particles) ? read_book_particles(particles, accelerations)
                                                     : read_particles<2>(particles);
  if (s.size() != p.particle_count)
    throw InputError({path, need(0).line, "N"},
                     "particle count " + std::to_string(p.particle_count) + " but " + particles +
                         " holds " + std::to_string(s.size()));
  const geometry::SpacingEstimate e = geometry::lattice_spacing(s.x);
  if (off_lattice) *off_lattice = e.off_lattice;
  p.spacing = e.spacing;
  p.smoothing_length = 1.2 * e.spacing;
  int first = 0, final = 0;
  for (int i = 0; i < s.size(); ++i)
    if (s.pmat[i] != 0) {
      if (!first) first = s.id[i];
      final = s.id[i];
    }
  if (first) p.tracks = {{first, "first"}, {final, "last"}};
  if (first == final && first) p.tracks.pop_back();
  const auto problems = check_parameters(p);
  if (!problems.empty()) {
    std::string msg = "invalid parameters:";
    for (const auto& q : problems) msg += "\n  " + q;
    throw InputError({path, 0, ""}, msg);
  }
  return p;
}

bool is_book_particles(const std::string& path) {
  RecordFile file(path);
  return !file.records().empty() && file.records().front().tokens.size() == 6;
}

ParticleSet read_book_particles(const std::string& path, int& nonzero_accelerations) {
  RecordFile file(path);
  const auto& recs = file.records();
  ParticleSet s;
  s.resize_geometry(static_cast<int>(recs.size()));
  nonzero_accelerations = 0;
  int i = 0;
  for (const Record& r : recs) {
    if (r.tokens.size() != 6)
      file.fail(r, "", "expected the book's 6 fields (x y ax ay pmat pnbf), found " +
                           std::to_string(r.tokens.size()));
    s.id[i] = i + 1;
    s.x[i] = {file.number(r, 0, "x"), file.number(r, 1, "y")};
    const double ax = file.number(r, 2, "ax"), ay = file.number(r, 3, "ay");
    if (ax != 0.0 || ay != 0.0) ++nonzero_accelerations;
    s.v[i] = {0.0, 0.0};
    const long pmat = file.integer(r, 4, "pmat");
    if (pmat < 0) file.fail(r, "pmat", "material must be 0 (boundary) or a positive id");
    const long pnbf = file.integer(r, 5, "pnbf");
    if (pnbf < 0 || pnbf > 3) file.fail(r, "pnbf", "must be 0 (free), 1 (x), 2 (y) or 3 (both)");
    s.pmat[i] = static_cast<int>(pmat);
    s.pnbf[i] = static_cast<int>(pnbf);
    s.layer[i] = 0;
    s.normal[i] = {0.0, 0.0};
    s.gauge[i] = 0;
    ++i;
  }
  return s;
}

}  // namespace sph::io
