// The wall pressure of Adami et al. (2012): a hydrostatic column over a floor gives the floor
// particles the hydrostatic pressure at their own depth, exactly for a linear field.
#include "sph/physics/wall_pressure_adami2012.h"

#include <gtest/gtest.h>

#include "../test_support.h"
#include "sph/neighbors/cell_search.h"

namespace nb = sph::neighbors;
namespace kn = sph::kernels;
namespace ph = sph::physics;

TEST(WallPressure, HydrostaticColumnExtendsIntoTheFloor) {
  const double dx = 0.01, rho0 = 1000.0, g = 9.8, H = 0.2;
  // 10 x 20 water particles above y = 0 and three floor rows below it.
  std::vector<sph::Vec2> x = sph::test::square_lattice(10, 20, dx);
  const int nw = static_cast<int>(x.size());
  for (int r = 0; r < 3; ++r)
    for (int i = 0; i < 10; ++i) x.push_back({(i + 0.5) * dx, -(r + 0.5) * dx});
  sph::ParticleSet s = sph::test::material_set(x, sph::Mode::Water, rho0 * dx * dx, rho0);
  for (int i = nw; i < s.size(); ++i) s.pmat[i] = 0;
  for (int i = 0; i < nw; ++i) s.p[i] = rho0 * g * (H - s.x[i].y);
  kn::Kernel2 k;
  kn::make_kernel("bspline", 1.2 * dx, k);
  nb::NeighborRows rows;
  nb::cell_search(s.x, kn::support_of(k), rows);
  nb::PairList pairs;
  nb::build_pairs(s.x, rows, k, pairs);
  const ph::TaitEOS eos{rho0, 20.0, 7.0};
  ph::wall_pressure(s, pairs, eos, {0.0, -g}, s.p, s.rho);
  for (int i = nw; i < s.size(); ++i) {
    if (s.x[i].y < -2 * 1.2 * dx) {  // the third row is out of the material's reach
      EXPECT_EQ(s.p[i], 0.0);
      EXPECT_EQ(s.rho[i], rho0);
      continue;
    }
    EXPECT_NEAR(s.p[i], rho0 * g * (H - s.x[i].y), 1e-9 * rho0 * g * H);
    EXPECT_NEAR(ph::tait_pressure(eos, s.rho[i]), s.p[i], 1e-6 * s.p[i]);
  }
  // Material entries are left alone.
  EXPECT_DOUBLE_EQ(s.p[0], rho0 * g * (H - 0.5 * dx));
}
