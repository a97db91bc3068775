#include "sph/physics/particle_shifting_lind2012.h"

#include <algorithm>
#include <cmath>

#include "sph/neighbors/parallel_threshold.h"
#include "sph/physics/velocity_gradient.h"

namespace sph::physics {

namespace {
// (grad v) d: the change of v over the displacement d.
inline Vec2 taylor_step(const VelocityGradient& L, const Vec2& d) {
  return {L.xx * d.x + L.xy * d.y, L.yx * d.x + L.yy * d.y};
}
inline Vec3 taylor_step(const VelocityGradient3& L, const Vec3& d) {
  return {L.a[0][0] * d.x + L.a[0][1] * d.y + L.a[0][2] * d.z,
          L.a[1][0] * d.x + L.a[1][1] * d.y + L.a[1][2] * d.z,
          L.a[2][0] * d.x + L.a[2][1] * d.y + L.a[2][2] * d.z};
}
}  // namespace

template <int D>
double shift_particles(ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pl, const std::vector<double>& rho,
                       const std::vector<char>& free_surface, double A, double h, double dx,
                       double dt, double w_dx, bool correct_velocity, ShiftWork<D>& work) {
  constexpr double R = 0.2;  // Lind et al. (2012): R = 0.2, n = 4
  const int n = s.size();
  std::vector<Vec<D>>& shift = work.shift;
  shift.assign(n, Vec<D>{});
  double largest = 0.0;
#pragma omp parallel for reduction(max : largest) schedule(static) if (run_parallel(n))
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
  if (correct_velocity && largest > 0) {
    work.material.resize(n);
    for (int i = 0; i < n; ++i) work.material[i] = !s.is_boundary(i);
    velocity_gradient(pl, s.m, rho, s.v, work.material, work.L);
#pragma omp parallel for schedule(static) if (run_parallel(n))
    for (int i = 0; i < n; ++i)
      if (work.material[i]) s.v[i] += taylor_step(work.L[i], shift[i]);
  }
  for (int i = 0; i < n; ++i) s.x[i] += shift[i];
  return largest;
}

template double shift_particles<2>(ParticleSetOf<2>&, const neighbors::PairListOf<Vec2>&,
                                   const std::vector<double>&, const std::vector<char>&, double,
                                   double, double, double, double, bool, ShiftWork<2>&);
template double shift_particles<3>(ParticleSetOf<3>&, const neighbors::PairListOf<Vec3>&,
                                   const std::vector<double>&, const std::vector<char>&, double,
                                   double, double, double, double, bool, ShiftWork<3>&);

}  // namespace sph::physics
