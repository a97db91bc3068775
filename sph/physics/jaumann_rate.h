#pragma once
// Objective (Jaumann) stress-rate update of one particle over one step, book 2.4.2.2.
//
//   d sigma / dt = sigma_hat + W sigma + sigma W^T                       (eq. 2.92, 2.94)
//   sigma_hat    = constitutive rate for the strain rate D (eq. 2.95; the law's increment)
//   D = (L + L^T) / 2 (eq. 2.96),  W = (L - L^T) / 2 (eq. 2.93),  L_ij = dv_i / dx_j
//
// In 2D W = [[0, w], [-w, 0]] with w = W_xy = (dv_x/dy - dv_y/dx) / 2, and the rotation terms
// are those of eqs. 2.99-2.101 (which are printed correctly):
//   sxx' = 2 w sxy,  syy' = -2 w sxy,  sxy' = w (syy - sxx),  szz' = 0.
//
// Misprints corrected (the SPH sums the solid scheme should use):
// - eqs. 2.97 / 2.98 and 2.102-2.107 mix the components: each of D_xx, D_xy, w_xy there is
//   not a component of (L +- L^T)/2. The correct discrete forms follow from
//   L_ab = sum_j (m_j / rho_j) (v_a^j - v_a^i) dW_ij / dx_b   (add_pair_to_velocity_gradient)
//   as D_xx = L_xx, D_yy = L_yy, D_xy = (L_xy + L_yx) / 2 (no factor 1/2 on D_xx, D_yy) and
//   w_xy = (L_xy - L_yx) / 2 = -w_yx; the diagonal spin w_xx = w_yy is identically zero
//   (eqs. 2.105, 2.106 print non-zero sums).
//
// Use per particle (jaumann_step): the law receives the strain increment D dt and the stress
// already rotated; RotationScheme::Strang rotates exactly (Q sigma Q^T, Q = exp(W dt/2)) half
// a step before and after the law, so invariants (and so yield-surface consistency) are kept
// exactly and the update is second order for the hypoelastic case; RotationScheme::Explicit
// is the book's forward-Euler form (rotation rate at sigma^n, then the law), first order.
//
// 3D (VelocityGradient3, Stress3): the same with the full tensors, W sigma + sigma W^T for
// W = (L - L^T)/2 and Q = exp(W dt) by Rodrigues' formula; for a plane motion it is the 2D
// update with sigma_zz carried unchanged.
#include "sph/physics/stress3.h"

namespace sph::physics {

struct VelocityGradient {
  double xx = 0.0;   // dv_x / dx
  double xy = 0.0;   // dv_x / dy
  double yx = 0.0;   // dv_y / dx
  double yy = 0.0;   // dv_y / dy
};

// L_i += V_j (v_j - v_i) (x) grad_i W_ij for one neighbour j (V_j = m_j / rho_j).
inline void add_pair_to_velocity_gradient(VelocityGradient& L, double volume_j, double dvx,
                                          double dvy, double dWdx, double dWdy) {
  L.xx += volume_j * dvx * dWdx;
  L.xy += volume_j * dvx * dWdy;
  L.yx += volume_j * dvy * dWdx;
  L.yy += volume_j * dvy * dWdy;
}

// Strain rate D (eq. 2.96), tensor components.
constexpr Strain2 strain_rate(const VelocityGradient& L) {
  return {L.xx, L.yy, 0.5 * (L.xy + L.yx)};
}
// Spin w = W_xy (eq. 2.93).
constexpr double spin(const VelocityGradient& L) { return 0.5 * (L.xy - L.yx); }

// The rotation part W sigma + sigma W^T of the Cauchy stress rate (eqs. 2.99-2.101).
constexpr Stress2 jaumann_rotation_rate(const Stress2& s, double w) {
  return {2.0 * w * s.xy, -2.0 * w * s.xy, 0.0, w * (s.yy - s.xx)};
}
// Forward-Euler rotation over dt: s + dt (W s + s W^T).
constexpr Stress2 rotate_explicit(const Stress2& s, double w, double dt) {
  return s + jaumann_rotation_rate(s, w) * dt;
}
// Exact solution of d sigma/dt = W sigma + sigma W^T over dt for constant W: Q s Q^T with
// Q = exp(W dt) = [[cos, sin], [-sin, cos]] of angle w dt. Keeps all invariants.
Stress2 rotate_exact(const Stress2& s, double w, double dt);

enum class RotationScheme { Explicit, Strang };

// 3D: L(a, b) = dv_a / dx_b.
struct VelocityGradient3 {
  double a[3][3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
};

template <int D>
struct VelocityGradientType;
template <>
struct VelocityGradientType<2> {
  using type = VelocityGradient;
};
template <>
struct VelocityGradientType<3> {
  using type = VelocityGradient3;
};
template <int D>
using VelocityGradientOf = typename VelocityGradientType<D>::type;

constexpr Strain3 strain_rate(const VelocityGradient3& L) {
  return {L.a[0][0], L.a[1][1], L.a[2][2], 0.5 * (L.a[0][1] + L.a[1][0]),
          0.5 * (L.a[0][2] + L.a[2][0]), 0.5 * (L.a[1][2] + L.a[2][1])};
}
// W sigma + sigma W^T for W = (L - L^T)/2.
Stress3 jaumann_rotation_rate(const Stress3& s, const VelocityGradient3& L);
Stress3 rotate_explicit(const Stress3& s, const VelocityGradient3& L, double dt);
// Q s Q^T with Q = exp(W dt).
Stress3 rotate_exact(const Stress3& s, const VelocityGradient3& L, double dt);

template <class Law>
Stress3 jaumann_step(const Stress3& s, const VelocityGradient3& L, double dt,
                     RotationScheme scheme, Law&& law) {
  const Strain3 de = strain_rate(L) * dt;
  if (scheme == RotationScheme::Explicit) return law(rotate_explicit(s, L, dt), de);
  const Stress3 half = rotate_exact(s, L, 0.5 * dt);
  return rotate_exact(law(half, de), L, 0.5 * dt);
}

// One step of one particle: law(stress, strain_increment) -> new stress is the pointwise
// constitutive update (linear_elastic_update, drucker_prager_update(...).stress, the
// Cam-Clay update with its state captured); it receives D dt and the rotated stress.
template <class Law>
Stress2 jaumann_step(const Stress2& s, const VelocityGradient& L, double dt,
                     RotationScheme scheme, Law&& law) {
  const Strain2 de = strain_rate(L) * dt;
  const double w = spin(L);
  if (scheme == RotationScheme::Explicit) return law(rotate_explicit(s, w, dt), de);
  const Stress2 half = rotate_exact(s, w, 0.5 * dt);
  return rotate_exact(law(half, de), w, 0.5 * dt);
}

}  // namespace sph::physics
