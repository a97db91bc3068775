// The speed a scene's energy allows a material particle (the health check of every mode).
#include "sph/run/energy_speed.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.h"

namespace {

using sph::Vec2;

// A 4 x 4 block of material 1 m x 1 m on a floor row at y = -0.25, lowest point y = -0.25.
sph::ParticleSet block_on_a_floor() {
  std::vector<Vec2> x = sph::test::square_lattice(4, 4, 0.25);
  for (int i = 0; i < 6; ++i) x.push_back({-0.25 + 0.25 * i, -0.25});
  sph::ParticleSet s = sph::test::material_set(x, sph::Mode::Water, 1.0, 1000.0);
  for (int i = 16; i < s.size(); ++i) s.pmat[i] = 0;
  return s;
}

Vec2 lower(const sph::ParticleSet& s) {
  Vec2 lo{1e300, 1e300};
  for (const Vec2& x : s.x) lo = {std::min(lo.x, x.x), std::min(lo.y, x.y)};
  return lo;
}
Vec2 upper(const sph::ParticleSet& s) {
  Vec2 hi{-1e300, -1e300};
  for (const Vec2& x : s.x) hi = {std::max(hi.x, x.x), std::max(hi.y, x.y)};
  return hi;
}

}  // namespace

TEST(EnergySpeed, IsTheFreeFallSpeedFromTheHighestParticleToTheLowestPoint) {
  const sph::ParticleSet s = block_on_a_floor();
  sph::Parameters p;
  p.gy = -9.81;
  const sph::run::EnergySpeed e =
      sph::run::energy_speed<2>(s, lower(s), upper(s), sph::physics::BodyForce(p), 0.0);
  EXPECT_NEAR(e.fall, 0.875 + 0.25, 1e-12);   // from y = 0.875 to the floor row
  EXPECT_DOUBLE_EQ(e.speed(), std::sqrt(2.0 * 9.81 * 1.125));
  EXPECT_EQ(e.initial, 0.0);
  EXPECT_EQ(e.walls, 0.0);
}

TEST(EnergySpeed, AddsTheInitialSpeedsAndTwiceTheFastestWall) {
  sph::ParticleSet s = block_on_a_floor();
  s.v[3] = {3.0, -4.0};     // material at 5 m/s
  s.v[18] = {0.5, 0.0};     // a wall moving at 0.5 m/s
  sph::Parameters p;
  p.gy = -9.81;
  const sph::run::EnergySpeed e =
      sph::run::energy_speed<2>(s, lower(s), upper(s), sph::physics::BodyForce(p), 0.0);
  EXPECT_DOUBLE_EQ(e.initial, 5.0);
  EXPECT_DOUBLE_EQ(e.walls, 0.5);
  EXPECT_DOUBLE_EQ(e.speed(), std::sqrt(25.0 + 2.0 * 9.81 * 1.125) + 1.0);
}

TEST(EnergySpeed, MeasuresTheFallAlongATurnedGravity) {
  // Gravity along -x: the fall is the block's width from its right column to the left end of
  // the floor, not its height.
  const sph::ParticleSet s = block_on_a_floor();
  sph::Parameters p;
  p.gx = -9.81;
  p.gy = 0.0;
  const sph::run::EnergySpeed e =
      sph::run::energy_speed<2>(s, lower(s), upper(s), sph::physics::BodyForce(p), 0.0);
  EXPECT_NEAR(e.fall, 0.875 + 0.25, 1e-12);
  sph::Parameters none;
  none.gy = 0.0;
  EXPECT_EQ(sph::run::energy_speed<2>(s, lower(s), upper(s), sph::physics::BodyForce(none), 0.0)
                .speed(), 0.0);
}

TEST(EnergySpeed, BoundsAShakenContainerByItsLargestForceAlongTheDiagonal) {
  const sph::ParticleSet s = block_on_a_floor();
  sph::Parameters p;
  p.gy = -9.81;
  p.shake_amplitude = 2.0;
  p.shake_frequency = 1.0;
  const sph::run::EnergySpeed e =
      sph::run::energy_speed<2>(s, lower(s), upper(s), sph::physics::BodyForce(p), 0.0);
  EXPECT_DOUBLE_EQ(e.gravity, 9.81 + 2.0);
  EXPECT_NEAR(e.fall, std::hypot(1.25, 1.125), 1e-12);
}
