// The body force of the container's frame: gravity turned by the tilt, less the base shaking.
#include "sph/physics/body_force.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ph = sph::physics;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST(BodyForce, IsTheSceneGravityExactlyWhenNothingVaries) {
  sph::Parameters p;
  p.gx = 0.25;
  p.gy = -9.81;
  const ph::BodyForce b(p);
  EXPECT_FALSE(b.varies());
  for (double t : {0.0, 1.0, 1e4}) {
    EXPECT_EQ(b.at(t).x, 0.25);
    EXPECT_EQ(b.at(t).y, -9.81);
  }
  EXPECT_TRUE(b.describe().empty());
}

TEST(BodyForce, TiltTurnsGravitySoThatTheFloorDescendsTowardsPlusX) {
  sph::Parameters p;
  p.gy = -9.8;
  p.tilt = std::atan(0.042) * 180.0 / kPi;   // Hamada's 4.2 % (book 6.3)
  p.tilt_time = 1.0;
  p.tilt_ramp = 2.0;
  const ph::BodyForce b(p);
  EXPECT_TRUE(b.varies());
  EXPECT_EQ(b.at(0.5).x, 0.0);                 // before the tilt
  EXPECT_EQ(b.at(0.5).y, -9.8);
  const sph::Vec2 g = b.at(10.0);              // after it: g (sin, -cos)
  EXPECT_NEAR(g.x / -g.y, 0.042, 1e-12);
  EXPECT_NEAR(std::hypot(g.x, g.y), 9.8, 1e-12);
  EXPECT_NEAR(b.tilt_angle(2.0), 0.5 * std::atan(0.042), 1e-15);   // half way up the ramp
  EXPECT_NEAR(b.largest(), 9.8, 1e-12);
}

TEST(BodyForce, InThreeDimensionsTheTiltTurnsTheXZPlane) {
  sph::Parameters p;
  p.dimension = 3;
  p.gy = 0.0;
  p.gz = -9.8;
  p.tilt = 10.0;
  const ph::BodyForce3 b(p);
  const sph::Vec3 g = b.at(0.0);               // tilt_time 0, no ramp: tilted from the start
  EXPECT_NEAR(g.x, 9.8 * std::sin(10.0 * kPi / 180.0), 1e-12);
  EXPECT_EQ(g.y, 0.0);
  EXPECT_NEAR(g.z, -9.8 * std::cos(10.0 * kPi / 180.0), 1e-12);
}

TEST(BodyForce, ShakingSubtractsTheBaseAccelerationAlongXBetweenStartAndEnd) {
  sph::Parameters p;
  p.gy = -9.8;
  p.shake_amplitude = 2.0;
  p.shake_frequency = 1.0;
  p.shake_start = 0.5;
  p.shake_end = 9.5;
  const ph::BodyForce b(p);
  EXPECT_EQ(b.at(0.4).x, 0.0);
  // A quarter period after the start the table accelerates at +A: the material feels -A.
  EXPECT_NEAR(b.at(0.75).x, -2.0, 1e-12);
  EXPECT_NEAR(b.at(1.25).x, 2.0, 1e-12);
  EXPECT_EQ(b.at(0.75).y, -9.8);
  EXPECT_EQ(b.at(9.6).x, 0.0);                 // after the end
  EXPECT_NEAR(b.largest(), 11.8, 1e-12);
  EXPECT_NE(b.describe().find("1 Hz"), std::string::npos);
}

TEST(BodyForce, ARecordIsLinearBetweenItsRowsAndNothingOutside) {
  sph::Parameters p;
  p.gy = -9.8;
  p.shake_start = 1.0;   // the record's time 0 is t = 1 s
  p.shake_record_t = {0.0, 0.5, 1.0, 2.0};
  p.shake_record_a = {0.0, 2.0, -1.0, 3.0};
  const ph::BodyForce b(p);
  EXPECT_TRUE(b.varies());
  EXPECT_EQ(b.at(0.9).x, 0.0);                     // before the record
  EXPECT_NEAR(b.at(1.25).x, -1.0, 1e-12);          // the material feels -a
  EXPECT_NEAR(b.at(1.5).x, -2.0, 1e-12);           // on a row
  EXPECT_NEAR(b.at(1.75).x, -0.5, 1e-12);
  EXPECT_NEAR(b.at(2.5).x, -1.0, 1e-12);
  EXPECT_NEAR(b.at(3.0).x, -3.0, 1e-12);           // the last row
  EXPECT_EQ(b.at(3.01).x, 0.0);                    // after it
  EXPECT_EQ(b.at(1.75).y, -9.8);
  EXPECT_NEAR(b.largest(), 12.8, 1e-12);
  EXPECT_NE(b.describe().find("4 rows"), std::string::npos) << b.describe();
}

TEST(BodyForce, ParameterChecksNameTheField) {
  sph::Parameters p;
  p.tilt = 50;
  p.shake_amplitude = 1.0;
  p.shake_frequency = 0.0;
  p.shake_start = 2.0;
  p.shake_end = 1.0;
  std::string all;
  for (const auto& m : sph::check_parameters(p)) all += m + "\n";
  EXPECT_NE(all.find("TILT:"), std::string::npos) << all;
  EXPECT_NE(all.find("SHAKEF:"), std::string::npos) << all;
  EXPECT_NE(all.find("SHAKET1:"), std::string::npos) << all;
}
