// The excess pore pressure: zero under a hydrostatic water column, the excess where the pore
// water carries more, along a tilted gravity, in 3D.
#include "sph/physics/excess_pore_pressure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using sph::Vec2;
using sph::Vec3;

TEST(ExcessPorePressure, ZeroUnderAHydrostaticColumnTheExcessInTheSoilBelow) {
  // Water 10 x 6 at dx 0.01 (top particles at y = 0.055: the surface at 0.06), soil particles
  // inside it carrying 100 Pa more than hydrostatic, a wall row below.
  const double dx = 0.01, rho = 1000, g = 9.81;
  std::vector<Vec2> x;
  std::vector<double> p;
  std::vector<char> water, wall;
  auto add = [&](Vec2 xi, double pi, bool w, bool f) {
    x.push_back(xi), p.push_back(pi), water.push_back(w), wall.push_back(!f);
  };
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 6; ++j) {
      const Vec2 xi{(i + 0.5) * dx, (j + 0.5) * dx};
      add(xi, rho * g * (0.06 - xi.y), true, true);
      if (j < 3) add(xi, rho * g * (0.06 - xi.y) + 100.0, false, true);
    }
    add({(i + 0.5) * dx, -0.5 * dx}, 5e3, false, false);
  }
  std::vector<double> out;
  sph::physics::excess_pore_pressure<2>(x, p, water, wall, Vec2{0, -g}, rho, dx, out);
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (wall[k]) EXPECT_EQ(out[k], 0.0);
    else if (water[k]) EXPECT_NEAR(out[k], 0.0, 1e-9) << k;
    else EXPECT_NEAR(out[k], 100.0, 1e-9) << k;
  }
  // A soil particle beside the water, beyond the columns next to it: no hydrostatic part.
  add({0.2, 0.005}, 42.0, false, true);
  sph::physics::excess_pore_pressure<2>(x, p, water, wall, Vec2{0, -g}, rho, dx, out);
  EXPECT_EQ(out.back(), 42.0);
}

TEST(ExcessPorePressure, ColumnsAndDepthFollowATiltedGravity) {
  // A stack of water particles along the tilted vertical, hydrostatic along it.
  const double dx = 0.01, rho = 1000, g = 9.81, th = 0.2;
  const Vec2 down{g * std::sin(th), -g * std::cos(th)};
  const Vec2 up = down * (-1.0 / g);
  std::vector<Vec2> x;
  std::vector<double> p;
  for (int j = 0; j < 8; ++j) {
    x.push_back(up * ((j + 0.5) * dx) + Vec2{0.3, 0.1});
    p.push_back(rho * g * (8 - j - 0.5) * dx + (j == 2 ? 50.0 : 0.0));
  }
  std::vector<char> water(x.size(), 1), wall(x.size(), 0);
  std::vector<double> out;
  sph::physics::excess_pore_pressure<2>(x, p, water, wall, down, rho, dx, out);
  for (std::size_t k = 0; k < x.size(); ++k) EXPECT_NEAR(out[k], k == 2 ? 50.0 : 0.0, 1e-8) << k;
}

TEST(ExcessPorePressure, ThreeDimensionsZeroUnderHydrostatic) {
  const double dx = 0.02, rho = 1000, g = 9.81;
  std::vector<Vec3> x;
  std::vector<double> p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 5; ++k) {
        x.push_back({(i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx});
        p.push_back(rho * g * (5 * dx - x.back().z) + (k == 0 ? 7.0 : 0.0));
      }
  std::vector<char> water(x.size(), 1), wall(x.size(), 0);
  std::vector<double> out;
  sph::physics::excess_pore_pressure<3>(x, p, water, wall, Vec3{0, 0, -g}, rho, dx, out);
  for (std::size_t k = 0; k < x.size(); ++k)
    EXPECT_NEAR(out[k], x[k].z < dx ? 7.0 : 0.0, 1e-8) << k;
}
