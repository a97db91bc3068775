#include "sph/physics/bingham_uzuoka1998.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "sph/physics/viscosity_morris.h"

namespace sph::physics {

BinghamMaterial bingham_material(const Parameters& p) {
  BinghamMaterial m;
  m.eta0 = p.viscosity;
  m.cohesion = p.cohesion;
  m.tan_phi = std::tan(p.friction_angle * 3.14159265358979323846 / 180.0);
  m.eta_max = p.eta_max;
  return m;
}

double bingham_yield_stress(const BinghamMaterial& m, double sigma_n) {
  return std::max(sigma_n, 0.0) * m.tan_phi + m.cohesion;
}

double bingham_equivalent_viscosity(const BinghamMaterial& m, double tau_y, double gamma_dot) {
  // eta0 + tau_y / gamma >= eta_max  <=>  gamma (eta_max - eta0) <= tau_y: no division by a
  // vanishing (or NaN-free zero) shear rate.
  if (!(gamma_dot * (m.eta_max - m.eta0) > tau_y)) return m.eta_max;
  return m.eta0 + tau_y / gamma_dot;
}

void shear_rate(const ParticleSet& s, const neighbors::PairList& pl,
                const std::vector<double>& rho, double dx, double beta_max,
                std::vector<double>& gamma_dot, bool slip_walls) {
  const int n = s.size();
  gamma_dot.assign(n, 0.0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (s.is_boundary(i)) continue;
    double gxx = 0, gxy = 0, gyx = 0, gyy = 0;  // g_ab = d u_a / d x_b
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      const int j = pl.j[k];
      Vec2 du;
      if (s.is_boundary(j)) {
        if (slip_walls) continue;
        du = (s.v[i] - s.v[j]) * (-noslip_factor(s, j, s.x[i], dx, beta_max));
      }
      else
        du = s.v[j] - s.v[i];
      const double w = s.m[j] / rho[j];
      const Vec2 gw = pl.gradW[k];
      gxx += w * du.x * gw.x;
      gxy += w * du.x * gw.y;
      gyx += w * du.y * gw.x;
      gyy += w * du.y * gw.y;
    }
    const double dxy = 0.5 * (gxy + gyx);
    const double dd = gxx - gyy;
    gamma_dot[i] = std::sqrt(dd * dd + 4.0 * dxy * dxy);
  }
}

ViscosityLaw bingham_viscosity(const Parameters& p) {
  const BinghamMaterial mat = bingham_material(p);
  const double dx = p.spacing, beta_max = p.noslip_beta_max;
  const bool coulomb = p.wall_friction > 0;
  auto gamma = std::make_shared<std::vector<double>>();
  return [mat, dx, beta_max, gamma, coulomb](
             const ParticleSet& s, const neighbors::PairList& pairs,
             const std::vector<double>& rho, std::vector<double>& mu) {
    shear_rate(s, pairs, rho, dx, beta_max, *gamma, coulomb);
    const int n = s.size();
    mu.resize(n);
    double mu_max = 0.0;
    for (int i = 0; i < n; ++i) {
      if (s.is_boundary(i)) {
        mu[i] = mat.eta0;
        continue;
      }
      const double sigma_n = s.has_pressure() ? s.p[i] : 0.0;
      mu[i] = bingham_equivalent_viscosity(mat, bingham_yield_stress(mat, sigma_n), (*gamma)[i]);
      mu_max = std::max(mu_max, mu[i]);
    }
    return mu_max;
  };
}

}  // namespace sph::physics
