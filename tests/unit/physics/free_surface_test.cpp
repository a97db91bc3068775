// Free-surface flag of eq. 2.115: rho < beta rho0.
#include "sph/physics/free_surface.h"

#include <gtest/gtest.h>

#include "../test_support.h"
#include "sph/kernels/kernels.h"
#include "sph/neighbors/cell_search.h"

TEST(FreeSurface, FlagsBelowBetaRho0) {
  std::vector<char> flag;
  const std::vector<double> rho{1000.0, 899.9, 900.0, 950.0, 500.0, 1020.0};
  EXPECT_EQ(sph::physics::flag_free_surface(rho, 1000.0, 0.9, flag), 2);
  EXPECT_EQ(flag, (std::vector<char>{0, 1, 0, 0, 1, 0}));
  EXPECT_EQ(sph::physics::flag_free_surface(rho, 1000.0, 0.98, flag), 4);
  EXPECT_EQ(flag, (std::vector<char>{0, 1, 1, 1, 1, 0}));
  EXPECT_EQ(sph::physics::flag_free_surface({}, 1000.0, 0.9, flag), 0);
  EXPECT_TRUE(flag.empty());
}

// The position divergence of Lee et al. (2008) on a block of 20 x 12 particles: NDIM inside,
// the top row below 1.5 however tightly it is packed against the row beneath (the density
// criterion can be fooled by that packing; the geometric one is not).
TEST(FreeSurface, PositionDivergenceFlagsTheTopRowEvenWhenPacked) {
  const double dx = 0.005, rho0 = 1000.0;
  sph::kernels::Kernel2 kernel;
  ASSERT_TRUE(sph::kernels::make_kernel("bspline", 1.2 * dx, kernel));
  for (double squeeze : {1.0, 0.75}) {
    const int nx = 20, ny = 12;
    sph::ParticleSet s;
    s.resize_geometry(nx * ny);
    auto lat = sph::test::square_lattice(nx, ny, dx);
    for (int k = 0; k < nx * ny; ++k) {
      s.x[k] = lat[k];
      if (k / nx == ny - 1) s.x[k].y -= (1.0 - squeeze) * dx;  // the top row pushed down
      s.pmat[k] = 1;
    }
    s.m.assign(nx * ny, rho0 * dx * dx);
    sph::neighbors::NeighborRows rows;
    sph::neighbors::cell_search(s.x, sph::kernels::support_of(kernel), rows);
    sph::neighbors::PairList pairs;
    sph::neighbors::build_pairs(s.x, rows, kernel, pairs);
    std::vector<char> flag(nx * ny, 0);
    const std::vector<double> rho(nx * ny, 0.99 * rho0);
    sph::physics::flag_free_surface_divergence(s, pairs, rho, rho0, 1.5, flag);
    for (int i = 3; i < nx - 3; ++i) {
      EXPECT_TRUE(flag[(ny - 1) * nx + i]) << "top row, squeeze " << squeeze;
      EXPECT_FALSE(flag[(ny - 3) * nx + i]) << "third row, squeeze " << squeeze;
      EXPECT_FALSE(flag[(ny / 2) * nx + i]) << "interior, squeeze " << squeeze;
    }
  }
}

// A surface particle pressed into its neighbours (rho >= rho0) is not flagged by the
// divergence criterion: it keeps its pressure row, which pushes it apart from them. The same
// particle below rho0 is flagged.
TEST(FreeSurface, PositionDivergenceLeavesACompressedSurfaceParticleItsPressure) {
  const double dx = 0.005, rho0 = 1000.0;
  sph::kernels::Kernel2 kernel;
  ASSERT_TRUE(sph::kernels::make_kernel("bspline", 1.2 * dx, kernel));
  const int nx = 20, ny = 12, n = nx * ny;
  sph::ParticleSet s;
  s.resize_geometry(n);
  auto lat = sph::test::square_lattice(nx, ny, dx);
  for (int k = 0; k < n; ++k) {
    s.x[k] = lat[k];
    s.pmat[k] = 1;
  }
  s.m.assign(n, rho0 * dx * dx);
  sph::neighbors::NeighborRows rows;
  sph::neighbors::cell_search(s.x, sph::kernels::support_of(kernel), rows);
  sph::neighbors::PairList pairs;
  sph::neighbors::build_pairs(s.x, rows, kernel, pairs);
  const int top = (ny - 1) * nx + nx / 2;
  for (double rho_top : {0.97 * rho0, 1.0 * rho0, 1.3 * rho0}) {
    std::vector<double> rho(n, 0.99 * rho0);
    rho[top] = rho_top;
    std::vector<char> flag(n, 0);
    sph::physics::flag_free_surface_divergence(s, pairs, rho, rho0, 1.5, flag);
    EXPECT_EQ(flag[top] != 0, rho_top < rho0) << "rho " << rho_top;
    EXPECT_TRUE(flag[top - 1]) << "its neighbour on the surface, rho 0.99 rho0";
  }
}
