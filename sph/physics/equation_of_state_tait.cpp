#include "sph/physics/equation_of_state_tait.h"

#include <algorithm>
#include <cmath>

namespace sph::physics {

double tait_pressure(const TaitEOS& eos, double rho) {
  return eos.b() * (std::pow(rho / eos.rho0, eos.gamma) - 1.0);
}

double tait_density(const TaitEOS& eos, double p) {
  const double r = 1.0 + p / eos.b();
  return r > 0.0 ? eos.rho0 * std::pow(r, 1.0 / eos.gamma) : 0.0;
}

template <int D>
double reference_sound_speed(const ParticleSetOf<D>& s, Vec<D> g) {
  const double gn = norm(g);
  if (gn == 0.0) return 1.0;
  const Vec<D> down = g / gn;
  double lo = 1e300, hi = -1e300;
  const std::vector<Vec<D>>& x = s.x0.empty() ? s.x : s.x0;
  for (int i = 0; i < s.size(); ++i) {
    if (s.is_boundary(i)) continue;
    const double d = dot(x[i], down);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  const double height = hi > lo ? hi - lo : 0.0;
  return std::max(1.0, 10.0 * std::sqrt(2.0 * gn * height));
}

template double reference_sound_speed(const ParticleSetOf<2>&, Vec2);
template double reference_sound_speed(const ParticleSetOf<3>&, Vec3);

}  // namespace sph::physics
