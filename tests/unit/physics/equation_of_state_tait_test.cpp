// The Tait equation of state (book eq. 6.2) and the default sound speed.
#include "sph/physics/equation_of_state_tait.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.h"

namespace ph = sph::physics;

TEST(TaitEOS, ZeroAtTheReferenceDensityAndSoundSpeedC0There) {
  const ph::TaitEOS eos{1000.0, 20.0, 7.0};
  EXPECT_DOUBLE_EQ(ph::tait_pressure(eos, 1000.0), 0.0);
  // dp/drho at rho0 is c0^2 (eq. 6.2 with p0 = rho0 c0^2 / gamma).
  const double d = 1e-4;
  const double slope = (ph::tait_pressure(eos, 1000.0 + d) - ph::tait_pressure(eos, 1000.0 - d)) / (2 * d);
  EXPECT_NEAR(slope, 400.0, 1e-6 * 400.0);
  // 1 % compression: p0 ((1.01)^7 - 1) = 400 * 1000 / 7 * 0.0721354...
  EXPECT_NEAR(ph::tait_pressure(eos, 1010.0), 400.0 * 1000.0 / 7.0 * (std::pow(1.01, 7) - 1), 1e-9);
}

TEST(TaitEOS, DensityInvertsThePressure) {
  const ph::TaitEOS eos{1800.0, 35.0, 7.0};
  for (double rho : {1700.0, 1800.0, 1850.5, 1990.0})
    EXPECT_NEAR(ph::tait_density(eos, ph::tait_pressure(eos, rho)), rho, 1e-9 * rho);
  EXPECT_EQ(ph::tait_density(eos, -2.0 * eos.b()), 0.0);  // beyond full tension
}

TEST(TaitEOS, ReferenceSoundSpeedIsTenFreeFallSpeedsOfTheColumn) {
  // A column 0.2 m high (centres 0.0025 .. 0.1975 m: extent 0.195 m) under g = 9.8.
  auto s = sph::test::material_set(sph::test::square_lattice(4, 40, 0.005), sph::Mode::Water, 1, 1000);
  EXPECT_NEAR(ph::reference_sound_speed(s, {0.0, -9.8}), 10 * std::sqrt(2 * 9.8 * 0.195), 1e-9);
  // Gravity along x measures the extent along x (0.015 m).
  EXPECT_NEAR(ph::reference_sound_speed(s, {9.8, 0.0}), 10 * std::sqrt(2 * 9.8 * 0.015), 1e-9);
  EXPECT_EQ(ph::reference_sound_speed(s, {0.0, 0.0}), 1.0);
}
