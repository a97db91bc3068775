#include "sph/particles/fields.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace sph {

bool mode_holds(Mode mode, FieldGroup group) {
  switch (group) {
    case FieldGroup::Base: return true;
    case FieldGroup::Pressure: return mode_has_pressure(mode);
    case FieldGroup::Stress: return mode_has_stress(mode);
    case FieldGroup::CamClay: return mode == Mode::CamClay;
    case FieldGroup::PorePressure: return mode == Mode::SoilWater;
  }
  return false;
}

namespace {

// The pressure a run reports in MOVE.MGF and STEP.DAT: the pressure of a mode that has one
// (the soil-water mode: the water's), else the mean stress -(sxx + syy + szz) / 3.
template <int D>
double reported_pressure(const ParticleSetOf<D>& s, int i) {
  if (s.has_pressure()) return s.p[i];
  if (s.has_stress()) return -(s.stress.sxx[i] + s.stress.syy[i] + s.stress.szz[i]) / 3.0;
  return 0.0;
}

template <int D>
std::vector<FieldColumn<D>> make_columns() {
  using PS = ParticleSetOf<D>;
  using G = FieldGroup;
  constexpr unsigned S = kStateFile, M = kMoveFile, T = kStepFile, V = kVtkFile;
  constexpr ValueKind R = ValueKind::Real, I = ValueKind::Integer, F = ValueKind::Flag;
  std::vector<FieldColumn<D>> c;
  // name, unit, group, 3D only, kind, files, MOVE.MGF digits, STEP.DAT digits, get, set
  auto add = [&](const char* name, const char* unit, G g, bool only_3d, ValueKind kind,
                 unsigned files, int move_digits, int step_digits, double (*get)(const PS&, int),
                 void (*set)(PS&, int, double)) {
    if (only_3d && D != 3) return;
    c.push_back({name, unit, g, only_3d, kind, files, move_digits, step_digits, get, set});
  };
#define INT_FIELD(f) [](const PS& s, int i) { return double(s.f[i]); }, \
                     [](PS& s, int i, double v) { s.f[i] = int(std::lround(v)); }
#define REAL_FIELD(f) [](const PS& s, int i) { return double(s.f); }, \
                      [](PS& s, int i, double v) { s.f = v; }
#define DERIVED(expr) [](const PS& s, int i) { return double(expr); }, nullptr
  add("id", "", G::Base, false, I, S | M | T | V, 0, 0, INT_FIELD(id));
  add("pmat", "", G::Base, false, I, S | M | V, 0, 0, INT_FIELD(pmat));
  add("pnbf", "", G::Base, false, I, S, 0, 0, INT_FIELD(pnbf));
  add("layer", "", G::Base, false, I, S, 0, 0, INT_FIELD(layer));
  add("gauge", "", G::Base, false, I, S, 0, 0, INT_FIELD(gauge));
  add("x", "m", G::Base, false, R, S | M | T, 7, 8, REAL_FIELD(x[i][0]));
  add("y", "m", G::Base, false, R, S | M | T, 7, 8, REAL_FIELD(x[i][1]));
  add("z", "m", G::Base, true, R, S | M | T, 7, 8, REAL_FIELD(x[i][D - 1]));
  add("ux", "m", G::Base, false, R, T, 0, 6, DERIVED(s.x[i][0] - s.x0[i][0]));
  add("uy", "m", G::Base, false, R, T, 0, 6, DERIVED(s.x[i][1] - s.x0[i][1]));
  add("uz", "m", G::Base, true, R, T, 0, 6, DERIVED(s.x[i][D - 1] - s.x0[i][D - 1]));
  add("vx", "m/s", G::Base, false, R, S | M | T, 6, 6, REAL_FIELD(v[i][0]));
  add("vy", "m/s", G::Base, false, R, S | M | T, 6, 6, REAL_FIELD(v[i][1]));
  add("vz", "m/s", G::Base, true, R, S | M | T, 6, 6, REAL_FIELD(v[i][D - 1]));
  add("v", "m/s", G::Base, false, R, T, 0, 6, DERIVED(norm(s.v[i])));
  add("nx", "-", G::Base, false, R, S, 0, 0, REAL_FIELD(normal[i][0]));
  add("ny", "-", G::Base, false, R, S, 0, 0, REAL_FIELD(normal[i][1]));
  add("nz", "-", G::Base, true, R, S, 0, 0, REAL_FIELD(normal[i][D - 1]));
  add("x0", "m", G::Base, false, R, S, 0, 0, REAL_FIELD(x0[i][0]));
  add("y0", "m", G::Base, false, R, S, 0, 0, REAL_FIELD(x0[i][1]));
  add("z0", "m", G::Base, true, R, S, 0, 0, REAL_FIELD(x0[i][D - 1]));
  add("m", "kg", G::Base, false, R, S, 0, 0, REAL_FIELD(m[i]));
  add("p", "Pa", G::Base, false, R, M | T | V, 6, 6, DERIVED(reported_pressure(s, i)));
  add("rho", "kg/m3", G::Base, false, R, S | M | V, 6, 0, REAL_FIELD(rho[i]));
  add("p", "Pa", G::Pressure, false, R, S, 0, 0, REAL_FIELD(p[i]));
  add("free", "-", G::Pressure, false, F, S | M | V, 0, 0,
      [](const PS& s, int i) { return double(s.free_surface[i]); },
      [](PS& s, int i, double v) { s.free_surface[i] = v != 0.0; });
  add("sxx", "Pa", G::Stress, false, R, S | M | T | V, 6, 8, REAL_FIELD(stress.sxx[i]));
  add("syy", "Pa", G::Stress, false, R, S | M | T | V, 6, 8, REAL_FIELD(stress.syy[i]));
  add("szz", "Pa", G::Stress, false, R, S | M | T | V, 6, 8, REAL_FIELD(stress.szz[i]));
  add("sxy", "Pa", G::Stress, false, R, S | M | T | V, 6, 8, REAL_FIELD(stress.sxy[i]));
  add("sxz", "Pa", G::Stress, true, R, S | M | T | V, 6, 8, REAL_FIELD(stress.sxz[i]));
  add("syz", "Pa", G::Stress, true, R, S | M | T | V, 6, 8, REAL_FIELD(stress.syz[i]));
  add("exx", "-", G::Stress, false, R, S | T, 0, 8, REAL_FIELD(stress.exx[i]));
  add("eyy", "-", G::Stress, false, R, S | T, 0, 8, REAL_FIELD(stress.eyy[i]));
  add("ezz", "-", G::Stress, true, R, S | T, 0, 8, REAL_FIELD(stress.ezz[i]));
  add("exy", "-", G::Stress, false, R, S | T, 0, 8, REAL_FIELD(stress.exy[i]));
  add("exz", "-", G::Stress, true, R, S | T, 0, 8, REAL_FIELD(stress.exz[i]));
  add("eyz", "-", G::Stress, true, R, S | T, 0, 8, REAL_FIELD(stress.eyz[i]));
  add("epsp", "-", G::Stress, false, R, S | M | T | V, 6, 6, REAL_FIELD(stress.plastic_strain[i]));
  add("pc", "Pa", G::CamClay, false, R, S, 0, 0, REAL_FIELD(stress.pc[i]));
  add("e", "-", G::CamClay, false, R, S, 0, 0, REAL_FIELD(stress.void_ratio[i]));
  add("pex", "Pa", G::PorePressure, false, R, M | V, 6, 0, DERIVED(s.pex[i]));
#undef INT_FIELD
#undef REAL_FIELD
#undef DERIVED
  return c;
}

}  // namespace

template <int D>
const std::vector<FieldColumn<D>>& field_columns() {
  static const std::vector<FieldColumn<D>> columns = make_columns<D>();
  return columns;
}

template <int D>
std::vector<const FieldColumn<D>*> columns_of(Mode mode, FieldFile file) {
  std::vector<const FieldColumn<D>*> out;
  for (const FieldColumn<D>& c : field_columns<D>())
    if ((c.files & file) && mode_holds(mode, c.group)) out.push_back(&c);
  return out;
}

template <int D>
std::string column_label(const FieldColumn<D>& c) {
  return *c.unit ? std::string(c.name) + "[" + c.unit + "]" : std::string(c.name);
}

namespace {

template <int D>
std::string labels_of(Mode mode, FieldFile file) {
  std::string line;
  for (const FieldColumn<D>* c : columns_of<D>(mode, file)) line += " " + column_label(*c);
  return line;
}

}  // namespace

std::string column_labels(Mode mode, FieldFile file, int dimension) {
  return dimension == 3 ? labels_of<3>(mode, file) : labels_of<2>(mode, file);
}

template <int D>
RowFormat<D>::RowFormat(std::vector<const FieldColumn<D>*> columns, int FieldColumn<D>::*digits)
    : columns_(std::move(columns)) {
  const int n = static_cast<int>(columns_.size());
  for (int k = 0; k < n; ++k) {
    const FieldColumn<D>& c = *columns_[k];
    if (c.kind != ValueKind::Real) {
      segments_.push_back({k, 1, true, ""});
      continue;
    }
    if (segments_.empty() || segments_.back().integer || segments_.back().count == kChunk)
      segments_.push_back({k, 0, false, ""});
    Segment& g = segments_.back();
    g.format += (k ? " %." : "%.") + std::to_string(c.*digits) + "g";
    ++g.count;
  }
}

template <int D>
int RowFormat<D>::write(char* buf, std::size_t size, const ParticleSetOf<D>& s, int i) const {
  int len = 0;
  for (const Segment& g : segments_) {
    if (g.integer) {
      if (g.first) buf[len++] = ' ';
      long v = std::lround(columns_[g.first]->get(s, i));
      if (v < 0) {
        buf[len++] = '-';
        v = -v;
      }
      char digits[24];
      int d = 0;
      do {
        digits[d++] = static_cast<char>('0' + v % 10);
        v /= 10;
      } while (v);
      while (d) buf[len++] = digits[--d];
      continue;
    }
    double v[kChunk] = {};
    for (int k = 0; k < g.count; ++k) v[k] = columns_[g.first + k]->get(s, i);
    len += std::snprintf(buf + len, size - len, g.format.c_str(), v[0], v[1], v[2], v[3], v[4],
                         v[5], v[6], v[7]);
  }
  return len;
}

template const std::vector<FieldColumn<2>>& field_columns<2>();
template const std::vector<FieldColumn<3>>& field_columns<3>();
template std::vector<const FieldColumn<2>*> columns_of<2>(Mode, FieldFile);
template std::vector<const FieldColumn<3>*> columns_of<3>(Mode, FieldFile);
template std::string column_label<2>(const FieldColumn<2>&);
template std::string column_label<3>(const FieldColumn<3>&);
template class RowFormat<2>;
template class RowFormat<3>;

}  // namespace sph
