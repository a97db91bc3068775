#include "sph/particles/particle_set.h"

namespace sph {

template <int D>
int ParticleSetOf<D>::material_count() const {
  int c = 0;
  for (int m : pmat) c += m != 0;
  return c;
}

template <int D>
void ParticleSetOf<D>::resize_geometry(int n) {
  id.resize(n);
  pmat.resize(n);
  pnbf.resize(n);
  layer.resize(n);
  gauge.resize(n);
  x.resize(n);
  v.resize(n);
  normal.resize(n);
}

template <int D>
void ParticleSetOf<D>::allocate_state(Mode mode) {
  const int n = size();
  x0 = x;
  m.assign(n, 0.0);
  rho.assign(n, 0.0);
  if (mode_has_pressure(mode)) {
    p.assign(n, 0.0);
    free_surface.assign(n, 0);
  }
  if (mode == Mode::SoilWater) pex.assign(n, 0.0);
  if (mode_has_stress(mode)) {
    StressFields& s = stress;
    for (auto* f : {&s.sxx, &s.syy, &s.szz, &s.sxy, &s.exx, &s.eyy, &s.exy, &s.plastic_strain})
      f->assign(n, 0.0);
    if constexpr (D == 3)
      for (auto* f : {&s.sxz, &s.syz, &s.ezz, &s.exz, &s.eyz}) f->assign(n, 0.0);
    if (mode == Mode::CamClay) {
      s.pc.assign(n, 0.0);
      s.void_ratio.assign(n, 0.0);
    }
    stress_allocated = true;
  }
}

namespace {

template <class T>
void compact(std::vector<T>& a, const std::vector<char>& gone) {
  if (a.empty()) return;
  std::size_t k = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!gone[i]) a[k++] = a[i];
  a.resize(k);
}

}  // namespace

template <int D>
int ParticleSetOf<D>::remove(const std::vector<char>& gone) {
  const int before = size();
  compact(id, gone);
  compact(pmat, gone);
  compact(pnbf, gone);
  compact(layer, gone);
  compact(gauge, gone);
  compact(x, gone);
  compact(v, gone);
  compact(normal, gone);
  compact(x0, gone);
  compact(m, gone);
  compact(rho, gone);
  compact(p, gone);
  compact(free_surface, gone);
  compact(pex, gone);
  // The carried acceleration belongs to the set before the removal: the scheme computes it
  // again from the particles that stay.
  a.clear();
  StressFields& s = stress;
  for (auto* f : {&s.sxx, &s.syy, &s.szz, &s.sxy, &s.exx, &s.eyy, &s.exy, &s.plastic_strain,
                  &s.pc, &s.void_ratio, &s.sxz, &s.syz, &s.ezz, &s.exz, &s.eyz})
    compact(*f, gone);
  return before - size();
}

template <int D>
std::size_t ParticleSetOf<D>::bytes() const {
  auto b = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t total = b(id) + b(pmat) + b(pnbf) + b(layer) + b(gauge) + b(x) + b(v) +
                      b(normal) + b(x0) + b(m) + b(rho) + b(p) + b(free_surface) + b(pex) + b(a);
  const StressFields& s = stress;
  for (const auto* f : {&s.sxx, &s.syy, &s.szz, &s.sxy, &s.exx, &s.eyy, &s.exy,
                        &s.plastic_strain, &s.pc, &s.void_ratio, &s.sxz, &s.syz, &s.ezz,
                        &s.exz, &s.eyz})
    total += b(*f);
  return total;
}

template struct ParticleSetOf<2>;
template struct ParticleSetOf<3>;

}  // namespace sph
