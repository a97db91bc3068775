#pragma once
// The 3D siblings of Stress2 / Strain2 (stress2.h): the full symmetric Cauchy stress and
// strain tensors, with the same sign conventions and the same operations, so that every law
// is written once for both (the 2D instantiation is the plane-strain law: its xz = yz = 0 and
// eps_zz = 0 are not stored). In 3D scenes z is the vertical (gravity along -z).
//
// StressOf<D> / StrainOf<D> name the types of a dimension; strain_deviator() gives the
// deviatoric part of a strain increment as a stress-shaped tensor (the Cam-Clay update).
#include <cmath>

#include "sph/physics/stress2.h"

namespace sph::physics {

struct Stress3 {
  double xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0, xz = 0.0, yz = 0.0;
};

struct Strain3 {
  double xx = 0.0, yy = 0.0, zz = 0.0;
  double xy = 0.0, xz = 0.0, yz = 0.0;   // tensor shear components (gamma / 2)
};

constexpr Stress3 operator+(const Stress3& a, const Stress3& b) {
  return {a.xx + b.xx, a.yy + b.yy, a.zz + b.zz, a.xy + b.xy, a.xz + b.xz, a.yz + b.yz};
}
constexpr Stress3 operator-(const Stress3& a, const Stress3& b) {
  return {a.xx - b.xx, a.yy - b.yy, a.zz - b.zz, a.xy - b.xy, a.xz - b.xz, a.yz - b.yz};
}
constexpr Stress3 operator*(const Stress3& a, double f) {
  return {a.xx * f, a.yy * f, a.zz * f, a.xy * f, a.xz * f, a.yz * f};
}
constexpr Stress3 operator*(double f, const Stress3& a) { return a * f; }
constexpr Strain3 operator*(const Strain3& a, double f) {
  return {a.xx * f, a.yy * f, a.zz * f, a.xy * f, a.xz * f, a.yz * f};
}

constexpr double trace(const Stress3& s) { return s.xx + s.yy + s.zz; }
constexpr double trace(const Strain3& e) { return e.xx + e.yy + e.zz; }
constexpr double mean_stress(const Stress3& s) { return trace(s) / 3.0; }
constexpr double pressure(const Stress3& s) { return -trace(s) / 3.0; }

constexpr Stress3 deviator(const Stress3& s) {
  const double m = mean_stress(s);
  return {s.xx - m, s.yy - m, s.zz - m, s.xy, s.xz, s.yz};
}
// s:s (each shear component counts twice).
constexpr double contract(const Stress3& d) {
  return d.xx * d.xx + d.yy * d.yy + d.zz * d.zz +
         2.0 * (d.xy * d.xy + d.xz * d.xz + d.yz * d.yz);
}
inline double sqrt_j2(const Stress3& s) { return std::sqrt(0.5 * contract(deviator(s))); }
inline double von_mises_q(const Stress3& s) { return std::sqrt(1.5 * contract(deviator(s))); }
constexpr Stress3 isotropic_plus(double mean, const Stress3& dev) {
  return {mean + dev.xx, mean + dev.yy, mean + dev.zz, dev.xy, dev.xz, dev.yz};
}
inline bool finite(const Stress3& s) {
  return std::isfinite(s.xx) && std::isfinite(s.yy) && std::isfinite(s.zz) &&
         std::isfinite(s.xy) && std::isfinite(s.xz) && std::isfinite(s.yz);
}
inline Strain3 clamp_increment(const Strain3& e) {
  auto c = [](double v) {
    if (!(v == v)) return 0.0;
    return v > kMaxStrainIncrement ? kMaxStrainIncrement
                                   : (v < -kMaxStrainIncrement ? -kMaxStrainIncrement : v);
  };
  return {c(e.xx), c(e.yy), c(e.zz), c(e.xy), c(e.xz), c(e.yz)};
}

// The deviatoric part of a strain increment, as a stress-shaped tensor (plane strain: the zz
// component is -tr/3, since eps_zz = 0).
constexpr Stress2 strain_deviator(const Strain2& de) {
  const double third = trace(de) / 3.0;
  return {de.xx - third, de.yy - third, -third, de.xy};
}
constexpr Stress3 strain_deviator(const Strain3& de) {
  const double third = trace(de) / 3.0;
  return {de.xx - third, de.yy - third, de.zz - third, de.xy, de.xz, de.yz};
}

// The strain type that goes with a stress type, and the types of a dimension.
template <class S>
struct StrainFor;
template <>
struct StrainFor<Stress2> {
  using type = Strain2;
};
template <>
struct StrainFor<Stress3> {
  using type = Strain3;
};
template <class S>
using StrainOfStress = typename StrainFor<S>::type;

template <int D>
struct StressTypes;
template <>
struct StressTypes<2> {
  using stress = Stress2;
  using strain = Strain2;
};
template <>
struct StressTypes<3> {
  using stress = Stress3;
  using strain = Strain3;
};
template <int D>
using StressOf = typename StressTypes<D>::stress;
template <int D>
using StrainOf = typename StressTypes<D>::strain;

}  // namespace sph::physics
