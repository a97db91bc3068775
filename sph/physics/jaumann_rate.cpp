#include "sph/physics/jaumann_rate.h"

#include <cmath>

namespace sph::physics {

Stress2 rotate_exact(const Stress2& s, double w, double dt) {
  const double theta = w * dt;
  if (!std::isfinite(theta)) return s;
  const double c = std::cos(theta), sn = std::sin(theta);
  const double c2 = c * c, s2 = sn * sn, cs = c * sn;
  Stress2 r;
  r.xx = c2 * s.xx + 2.0 * cs * s.xy + s2 * s.yy;
  r.yy = s2 * s.xx - 2.0 * cs * s.xy + c2 * s.yy;
  r.xy = cs * (s.yy - s.xx) + (c2 - s2) * s.xy;
  r.zz = s.zz;
  return r;
}

namespace {

using M3 = double[3][3];

void to_matrix(const Stress3& s, M3 m) {
  m[0][0] = s.xx; m[1][1] = s.yy; m[2][2] = s.zz;
  m[0][1] = m[1][0] = s.xy;
  m[0][2] = m[2][0] = s.xz;
  m[1][2] = m[2][1] = s.yz;
}

void spin_of(const VelocityGradient3& L, M3 w) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) w[r][c] = 0.5 * (L.a[r][c] - L.a[c][r]);
}

// A s B^T for symmetric s, returned as the symmetric part.
Stress3 sandwich(const M3 A, const M3 s, const M3 B) {
  double t[3][3] = {};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) t[r][c] += A[r][k] * s[k][c];
  double o[3][3] = {};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) o[r][c] += t[r][k] * B[c][k];
  return {o[0][0], o[1][1], o[2][2], 0.5 * (o[0][1] + o[1][0]), 0.5 * (o[0][2] + o[2][0]),
          0.5 * (o[1][2] + o[2][1])};
}

}  // namespace

Stress3 jaumann_rotation_rate(const Stress3& s, const VelocityGradient3& L) {
  double m[3][3], w[3][3];
  to_matrix(s, m);
  spin_of(L, w);
  double ws[3][3] = {};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) ws[r][c] += w[r][k] * m[k][c];
  // W s + s W^T = W s + (W s)^T, since s is symmetric.
  return {2.0 * ws[0][0], 2.0 * ws[1][1], 2.0 * ws[2][2], ws[0][1] + ws[1][0],
          ws[0][2] + ws[2][0], ws[1][2] + ws[2][1]};
}

Stress3 rotate_explicit(const Stress3& s, const VelocityGradient3& L, double dt) {
  return s + jaumann_rotation_rate(s, L) * dt;
}

Stress3 rotate_exact(const Stress3& s, const VelocityGradient3& L, double dt) {
  double w[3][3];
  spin_of(L, w);
  for (auto& row : w)
    for (double& v : row) v *= dt;
  const double theta2 = w[0][1] * w[0][1] + w[0][2] * w[0][2] + w[1][2] * w[1][2];
  if (!std::isfinite(theta2)) return s;
  if (theta2 == 0.0) return s;
  // Rodrigues: exp(W) = I + a W + b W^2, a = sin(t)/t, b = (1 - cos t)/t^2 (series near 0).
  const double t = std::sqrt(theta2);
  const double a = t < 1e-4 ? 1.0 - theta2 / 6.0 : std::sin(t) / t;
  const double b = t < 1e-4 ? 0.5 - theta2 / 24.0 : (1.0 - std::cos(t)) / theta2;
  double q[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      double w2 = 0.0;
      for (int k = 0; k < 3; ++k) w2 += w[r][k] * w[k][c];
      q[r][c] = (r == c ? 1.0 : 0.0) + a * w[r][c] + b * w2;
    }
  double m[3][3];
  to_matrix(s, m);
  return sandwich(q, m, q);
}

}  // namespace sph::physics
