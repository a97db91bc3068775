#include "sph/particles/particle_set.h"

#include "sph/particles/fields.h"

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
  for_each_state_array(*this, [&](auto& a, FieldGroup g, bool only_3d) {
    if (mode_holds(mode, g) && (D == 3 || !only_3d)) a.assign(n, {});
  });
  stress_allocated = mode_holds(mode, FieldGroup::Stress);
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
  for_each_geometry_array(*this, [&](auto& a) { compact(a, gone); });
  for_each_state_array(*this, [&](auto& a, FieldGroup, bool) { compact(a, gone); });
  // The carried acceleration belongs to the set before the removal: the scheme computes it
  // again from the particles that stay.
  a.clear();
  return before - size();
}

template <int D>
std::size_t ParticleSetOf<D>::bytes() const {
  std::size_t total = a.capacity() * sizeof(a[0]);
  auto add = [&](const auto& v) { total += v.capacity() * sizeof(v[0]); };
  for_each_geometry_array(*this, add);
  for_each_state_array(*this, [&](const auto& v, FieldGroup, bool) { add(v); });
  return total;
}

template struct ParticleSetOf<2>;
template struct ParticleSetOf<3>;

}  // namespace sph
