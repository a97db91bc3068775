#include "sph/analysis/ep_measures.h"

#include <cmath>

#include <gtest/gtest.h>

namespace {

const double kPi = 3.14159265358979323846;

TEST(BarOmega, SlenderBarIsTheWaveEquationsMode) {
  // A bar far thinner than long: omega = (pi / 2L) sqrt(E / rho), T = 4 L / c.
  const double w = sph::analysis::bar_omega(2e6, 0.3975, 1000, 0.2, 1e-6, 1e-6, false);
  EXPECT_NEAR(w, 0.5 * kPi / 0.2 * std::sqrt(2e6 / 1000.0), 1e-9 * w);
  // Plane strain stiffens the strip by 1 / (1 - nu^2).
  const double w2 = sph::analysis::bar_omega(2e6, 0.3975, 1000, 0.2, 1e-6, 1e-6, true);
  EXPECT_NEAR(w2 / w, 1.0 / std::sqrt(1.0 - 0.3975 * 0.3975), 1e-9);
}

TEST(BarOmega, LateralInertiaLowersTheFrequency) {
  // The 0.02 x 0.02 m bar of data/elastic-bar-3d: 1 + nu^2 k^2 (b^2 + h^2) / 12.
  const double k = 0.5 * kPi / 0.2, nu = 0.3975;
  const double w0 = k * std::sqrt(2e6 / 1000.0);
  const double w = sph::analysis::bar_omega(2e6, nu, 1000, 0.2, 0.02, 0.02, false);
  EXPECT_NEAR(w, w0 / std::sqrt(1.0 + nu * nu * k * k * 0.0008 / 12.0), 1e-9 * w0);
  EXPECT_LT(w, w0);
  EXPECT_GT(w, 0.999 * w0);   // a 0.03 % correction for this bar
  // No Poisson effect, no lateral motion, no correction.
  EXPECT_NEAR(sph::analysis::bar_omega(2e6, 0.0, 1000, 0.2, 0.02, 0.02, false), w0, 1e-9 * w0);
}

}  // namespace
