#include "sph/run/energy_speed.h"

#include <algorithm>
#include <cmath>

namespace sph::run {

double EnergySpeed::speed() const {
  return std::sqrt(initial * initial + 2.0 * gravity * fall) + 2.0 * walls;
}

template <int D>
EnergySpeed energy_speed(const ParticleSetOf<D>& s, const Vec<D>& lo, const Vec<D>& hi,
                         const physics::BodyForceOf<D>& body, double time) {
  EnergySpeed e;
  const bool varies = body.varies();
  const Vec<D> g = body.at(time);
  e.gravity = varies ? body.largest() : norm(g);
  // The lowest potential of the reach: a corner of the box (Phi is linear).
  double reach_low = 1e300;
  for (int corner = 0; corner < (1 << D); ++corner) {
    Vec<D> c;
    for (int k = 0; k < D; ++k) c[k] = (corner >> k) & 1 ? hi[k] : lo[k];
    reach_low = std::min(reach_low, -dot(g, c));
  }
  double start_high = -1e300;
  for (int i = 0; i < s.size(); ++i) {
    const double v = norm(s.v[i]);
    if (s.is_boundary(i)) {
      e.walls = std::max(e.walls, v);
      continue;
    }
    e.initial = std::max(e.initial, v);
    start_high = std::max(start_high, -dot(g, s.x[i]));
  }
  if (varies) {
    // A turning or shaking force: its largest magnitude along the whole diagonal.
    e.fall = norm(hi - lo);
  } else if (e.gravity > 0 && start_high > -1e300) {
    e.fall = std::max(0.0, start_high - reach_low) / e.gravity;
  }
  return e;
}

template EnergySpeed energy_speed<2>(const ParticleSetOf<2>&, const Vec<2>&, const Vec<2>&,
                                     const physics::BodyForceOf<2>&, double);
template EnergySpeed energy_speed<3>(const ParticleSetOf<3>&, const Vec<3>&, const Vec<3>&,
                                     const physics::BodyForceOf<3>&, double);

}  // namespace sph::run
