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

template <int D>
void shear_rate(const ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pl,
                const std::vector<double>& rho, double dx, double beta_max,
                std::vector<double>& gamma_dot, bool slip_walls) {
  using V = Vec<D>;
  const int n = s.size();
  gamma_dot.assign(n, 0.0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (s.is_boundary(i)) continue;
    double g[D][D] = {};  // g_ab = d u_a / d x_b
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      const int j = pl.j[k];
      V du;
      if (s.is_boundary(j)) {
        if (slip_walls) continue;
        du = (s.v[i] - s.v[j]) * (-noslip_factor(s, j, s.x[i], dx, beta_max));
      }
      else
        du = s.v[j] - s.v[i];
      const double w = s.m[j] / rho[j];
      const V gw = pl.gradW[k];
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) g[a][b] += w * du[a] * gw[b];
    }
    if constexpr (D == 2) {
      const double dxy = 0.5 * (g[0][1] + g[1][0]);
      const double dd = g[0][0] - g[1][1];
      gamma_dot[i] = std::sqrt(dd * dd + 4.0 * dxy * dxy);
    } else {
      const double tr = (g[0][0] + g[1][1] + g[2][2]) / 3.0;
      double dd = 0.0;  // D':D'
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) {
          const double dab = 0.5 * (g[a][b] + g[b][a]) - (a == b ? tr : 0.0);
          dd += dab * dab;
        }
      gamma_dot[i] = std::sqrt(2.0 * dd);
    }
  }
}

template <int D>
ViscosityLawOf<D> bingham_viscosity(const Parameters& p) {
  const BinghamMaterial mat = bingham_material(p);
  const double dx = p.spacing, beta_max = p.noslip_beta_max;
  const bool coulomb = p.wall_friction > 0;
  if (mat.cohesion == 0.0 && mat.tan_phi == 0.0) {
    // No yield stress: the material is the Newtonian fluid of viscosity eta0 (the book's
    // liquefied sand of 6.2.2 and 6.3, "an equivalent viscous fluid"). Eq. 4.6 gives eta0 at
    // every shear rate but zero, where it is 0 / 0 and the cap would make the fluid at rest
    // rigid; no shear rate is computed.
    const double eta0 = mat.eta0;
    return [eta0](const ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>&,
                  const std::vector<double>&, std::vector<double>& mu) {
      mu.assign(s.size(), eta0);
      return eta0;
    };
  }
  auto gamma = std::make_shared<std::vector<double>>();
  return [mat, dx, beta_max, gamma, coulomb](
             const ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pairs,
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

template void shear_rate<2>(const ParticleSetOf<2>&, const neighbors::PairListOf<Vec2>&,
                            const std::vector<double>&, double, double, std::vector<double>&, bool);
template void shear_rate<3>(const ParticleSetOf<3>&, const neighbors::PairListOf<Vec3>&,
                            const std::vector<double>&, double, double, std::vector<double>&, bool);
template ViscosityLawOf<2> bingham_viscosity<2>(const Parameters&);
template ViscosityLawOf<3> bingham_viscosity<3>(const Parameters&);

}  // namespace sph::physics
