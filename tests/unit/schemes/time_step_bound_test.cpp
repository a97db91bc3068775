// Stable time step of book eq. 2.108 and the limit that sets it.
#include "sph/schemes/time_step_bound.h"

#include <gtest/gtest.h>

#include <string>

#include <cmath>

namespace sc = sph::schemes;

TEST(TimeStepBound, ThreeLimitsOfEq2108) {
  sc::BoundInput in;
  in.h = 0.006;
  in.signal_speed = 2.0;           // 0.4 h / c = 1.2e-3
  in.acceleration = 9.8;           // 0.25 sqrt(h / f) = 6.186e-3
  in.kinematic_viscosity = 1e-6;   // 0.125 h^2 / nu = 4.5
  auto b = sc::time_step_bound(in);
  EXPECT_NEAR(b.dt, 1.2e-3, 1e-15);
  EXPECT_NE(std::string(b.limit).find("CFL"), std::string::npos) << b.limit;
  in.signal_speed = 0.1;           // 0.024
  b = sc::time_step_bound(in);
  EXPECT_NEAR(b.dt, 0.25 * std::sqrt(0.006 / 9.8), 1e-15);
  EXPECT_NE(std::string(b.limit).find("force"), std::string::npos) << b.limit;
  in.kinematic_viscosity = 1.0;    // 4.5e-6: a stiff Bingham soil
  b = sc::time_step_bound(in);
  EXPECT_NEAR(b.dt, 4.5e-6, 1e-18);
  EXPECT_NE(std::string(b.limit).find("viscous"), std::string::npos) << b.limit;
  // An implicit viscous term drops the viscous limit.
  in.explicit_viscosity = false;
  b = sc::time_step_bound(in);
  EXPECT_NE(std::string(b.limit).find("force"), std::string::npos) << b.limit;
  // Nothing moving, no force, no viscosity: no limit.
  b = sc::time_step_bound(sc::BoundInput{0.01, 0.0, 0.0, 0.0, true});
  EXPECT_TRUE(std::isinf(b.dt));
  EXPECT_STREQ(b.limit, "none");
}
