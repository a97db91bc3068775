#include "sph/physics/particle_shifting_lind2012.h"

#include <algorithm>
#include <cmath>

namespace sph::physics {

template <int D>
double shift_particles(ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pl, const std::vector<double>& rho,
                       const std::vector<char>& free_surface, double A, double h, double dx,
                       double dt, double w_dx) {
  constexpr double R = 0.2;  // Lind et al. (2012): R = 0.2, n = 4
  const int n = s.size();
  std::vector<Vec<D>> shift(n);
  double largest = 0.0;
#pragma omp parallel for reduction(max : largest) schedule(static)
  for (int i = 0; i < n; ++i) {
    if (s.is_boundary(i)) continue;
    Vec<D> gc;
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      const int j = pl.j[k];
      const double q = w_dx > 0 ? pl.W[k] / w_dx : 0.0;
      gc += pl.gradW[k] * ((1.0 + R * q * q * q * q) * s.m[j] / rho[j]);
    }
    Vec<D> d = gc * (-A * h * norm(s.v[i]) * dt);
    if (free_surface[i]) {
      const double g = norm(gc);
      if (g > 0) {
        const Vec<D> nrm = gc / g;
        d -= nrm * dot(d, nrm);
      }
    }
    const double len = norm(d);
    if (len > 0.1 * dx) d *= 0.1 * dx / len;
    shift[i] = d;
    largest = std::max(largest, std::min(len, 0.1 * dx));
  }
  for (int i = 0; i < n; ++i) s.x[i] += shift[i];
  return largest;
}

template double shift_particles<2>(ParticleSetOf<2>&, const neighbors::PairListOf<Vec2>&,
                                   const std::vector<double>&, const std::vector<char>&, double,
                                   double, double, double, double);
template double shift_particles<3>(ParticleSetOf<3>&, const neighbors::PairListOf<Vec3>&,
                                   const std::vector<double>&, const std::vector<char>&, double,
                                   double, double, double, double);

}  // namespace sph::physics
