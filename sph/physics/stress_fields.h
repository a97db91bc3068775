#pragma once
// The stress tensor of particle i as the laws see it (Stress2 in 2D: plane strain with
// sigma_zz; Stress3 in 3D), read from and written to the particle set's stress arrays, and the
// total strain accumulated there.
#include "sph/particles/particle_set.h"
#include "sph/physics/stress3.h"

namespace sph::physics {

inline void stress_at(const StressFields& st, int i, Stress2& s) {
  s = {st.sxx[i], st.syy[i], st.szz[i], st.sxy[i]};
}
inline void stress_at(const StressFields& st, int i, Stress3& s) {
  s = {st.sxx[i], st.syy[i], st.szz[i], st.sxy[i], st.sxz[i], st.syz[i]};
}
template <int D>
StressOf<D> stress_at(const StressFields& st, int i) {
  StressOf<D> s;
  stress_at(st, i, s);
  return s;
}

inline void store_stress(StressFields& st, int i, const Stress2& s) {
  st.sxx[i] = s.xx;
  st.syy[i] = s.yy;
  st.szz[i] = s.zz;
  st.sxy[i] = s.xy;
}
inline void store_stress(StressFields& st, int i, const Stress3& s) {
  st.sxx[i] = s.xx;
  st.syy[i] = s.yy;
  st.szz[i] = s.zz;
  st.sxy[i] = s.xy;
  st.sxz[i] = s.xz;
  st.syz[i] = s.yz;
}

inline void add_strain(StressFields& st, int i, const Strain2& de) {
  st.exx[i] += de.xx;
  st.eyy[i] += de.yy;
  st.exy[i] += de.xy;
}
inline void add_strain(StressFields& st, int i, const Strain3& de) {
  st.exx[i] += de.xx;
  st.eyy[i] += de.yy;
  st.ezz[i] += de.zz;
  st.exy[i] += de.xy;
  st.exz[i] += de.xz;
  st.eyz[i] += de.yz;
}

}  // namespace sph::physics
