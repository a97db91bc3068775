#pragma once
// The Tait equation of state of the weakly compressible water, book eq. 6.2 (Batchelor 1967;
// Monaghan 1994):
//   p = p0 ((rho / rho0)^gamma - 1),   p0 = rho0 c0^2 / gamma,
// so that c0 is the speed of sound at rho0 (dp/drho = c0^2 there). The book leaves p0 to the
// user; tying it to c0 is Monaghan's choice and the one that makes the time step (0.25 h / c0)
// and the density error (about (v / c0)^2) follow from a single number. The book prints the
// result as p_d and calls it the pressure of the liquid; it is the gauge pressure (0 at rho0).
#include <vector>

#include "sph/core/vec2.h"
#include "sph/particles/particle_set.h"

namespace sph::physics {

struct TaitEOS {
  double rho0 = 1000.0;   // reference density [kg/m3]
  double c0 = 10.0;       // sound speed at rho0 [m/s]
  double gamma = 7.0;
  double b() const { return rho0 * c0 * c0 / gamma; }  // p0 of eq. 6.2 [Pa]
};

double tait_pressure(const TaitEOS& eos, double rho);
// The density of pressure p (the inverse of eq. 6.2); p below -p0 gives 0.
double tait_density(const TaitEOS& eos, double p);

// The sound speed a scene gets when it gives none: ten times the largest speed a free fall
// from the top of the material to its lowest point reaches, sqrt(2 |g| H) with H the material's
// extent along g in its initial positions x0 (unchanged by a restart), so that the density
// varies by about 1 % (Monaghan 1994). At least 1 m/s for a scene without gravity.
template <int D>
double reference_sound_speed(const ParticleSetOf<D>& s, Vec<D> g);

}  // namespace sph::physics
