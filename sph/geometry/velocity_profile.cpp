#include "sph/geometry/velocity_profile.h"

#include <cmath>

namespace sph::geometry {

double cantilever_mode1_velocity(double x, double length, double vf, double c0) {
  if (x <= 0.0 || !(length > 0.0)) return 0.0;
  const double kl = kCantileverKL, k = kl / length;
  const double M = std::sin(kl) + std::sinh(kl);
  const double N = std::cos(kl) + std::cosh(kl);
  const double Q = 2.0 * (std::cos(kl) * std::sinh(kl) - std::sin(kl) * std::cosh(kl));
  const double kx = k * x;
  return vf * c0 *
         (M * (std::cos(kx) - std::cosh(kx)) - N * (std::sin(kx) - std::sinh(kx))) / Q;
}

double bar_mode1_velocity(double x, double length, double v0) {
  if (x <= 0.0 || !(length > 0.0)) return 0.0;
  if (x >= length) return v0;
  return v0 * std::sin(0.5 * 3.14159265358979323846 * x / length);
}

}  // namespace sph::geometry
