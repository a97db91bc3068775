#pragma once
// Monaghan's artificial viscosity for the solid scheme, book eqs. 2.60-2.64 (Monaghan and
// Gingold 1983; Monaghan 1992):
//   Pi_ij = (-a cbar mu_ij + b mu_ij^2) / rhobar     when v_ij . x_ij < 0, else 0
//   mu_ij = h v_ij . x_ij / (|x_ij|^2 + k h^2),  cbar = (c_i + c_j)/2,  rhobar = (rho_i + rho_j)/2
// and it enters the momentum equation as -m_j Pi_ij grad_i W_ij (eq. 2.60).
//
// Misprints corrected: eq. 2.62 prints mu_ij = h (v_i - v_j) |x_ij| / (|x_ij|^2 + k h^2), a
// vector; Monaghan's mu_ij is the scalar h (v_i - v_j).(x_i - x_j) / (...). The book also
// omits the switch: Pi acts only between approaching particles (v_ij . x_ij < 0), otherwise
// it would resist separation and damp rigid rotation.
#include <vector>

#include "sph/core/vec.h"
#include "sph/neighbors/pair_list.h"

namespace sph::physics {

struct MonaghanViscosity {
  double a = 1.0;    // linear (bulk) coefficient, eq. 2.61
  double b = 1.0;    // quadratic (von Neumann-Richtmyer) coefficient
  double k = 0.01;   // singularity guard of eq. 2.62
  double h = 0.0;    // smoothing length [m]
};

// Pi_ij [m2/s2 ... Pa m3/kg] for one pair.
template <class V>
inline double monaghan_pi(const MonaghanViscosity& av, V vij, V xij, double cbar,
                          double rhobar) {
  const double vx = dot(vij, xij);
  if (vx >= 0.0) return 0.0;
  const double mu = av.h * vx / (norm2(xij) + av.k * av.h * av.h);
  return (-av.a * cbar * mu + av.b * mu * mu) / rhobar;
}

// acc_i += -sum_j m_j Pi_ij grad_i W_ij for every particle i with active[i] (the others are
// left alone); c is the signal speed per particle (elastic wave speed), v the velocities the
// viscosity sees (the prescribed ones for boundary particles).
template <class V>
void add_monaghan_viscosity(const MonaghanViscosity& av, const neighbors::PairListOf<V>& pairs,
                            const std::vector<double>& m, const std::vector<double>& rho,
                            const std::vector<V>& v, const std::vector<double>& c,
                            const std::vector<char>& active, std::vector<V>& acc);

}  // namespace sph::physics
