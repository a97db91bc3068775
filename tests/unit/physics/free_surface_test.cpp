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
    sph::physics::flag_free_surface_divergence(s, pairs, rho, rho0, 1.5, 0.0, flag);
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
    sph::physics::flag_free_surface_divergence(s, pairs, rho, rho0, 1.5, 0.0, flag);
    EXPECT_EQ(flag[top] != 0, rho_top < rho0) << "rho " << rho_top;
    EXPECT_TRUE(flag[top - 1]) << "its neighbour on the surface, rho 0.99 rho0";
  }
}

// A particle alone against a wall (FSALONE): its summation counts the wall, so it reads
// rho >= rho0 and the divergence criterion leaves it its pressure row; its material neighbours
// alone give div r = 0, and the criterion flags it. A particle with half a support of material
// (the free surface of the block beside it, about 1) and the interior (2) are left alone.
TEST(FreeSurface, AParticleAloneAtAWallIsFreeWhateverItsDensity) {
  const double dx = 0.005, rho0 = 1000.0;
  sph::kernels::Kernel2 kernel;
  ASSERT_TRUE(sph::kernels::make_kernel("bspline", 1.2 * dx, kernel));
  // A wall block of 30 x 4 particles (y < 0), a water block of 10 x 6 on it at its left end,
  // and one water particle alone on the wall, far to the right.
  sph::ParticleSet s;
  std::vector<sph::Vec2> x;
  std::vector<int> mat;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 30; ++i) { x.push_back({(i + 0.5) * dx, -(j + 0.5) * dx}); mat.push_back(0); }
  const int block = static_cast<int>(x.size());
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 10; ++i) { x.push_back({(i + 0.5) * dx, (j + 0.5) * dx}); mat.push_back(1); }
  const int alone = static_cast<int>(x.size());
  x.push_back({25.5 * dx, 0.5 * dx});
  mat.push_back(1);
  const int n = static_cast<int>(x.size());
  s.resize_geometry(n);
  for (int k = 0; k < n; ++k) {
    s.x[k] = x[k];
    s.pmat[k] = mat[k];
  }
  s.m.assign(n, rho0 * dx * dx);
  sph::neighbors::NeighborRows rows;
  sph::neighbors::cell_search(s.x, sph::kernels::support_of(kernel), rows);
  sph::neighbors::PairList pairs;
  sph::neighbors::build_pairs(s.x, rows, kernel, pairs);
  const std::vector<double> rho(n, 1.04 * rho0);   // pressed: the divergence criterion flags none
  std::vector<char> flag(n, 0);
  EXPECT_EQ(sph::physics::flag_free_surface_divergence(s, pairs, rho, rho0, 1.5, 0.0, flag), 0);
  EXPECT_EQ(sph::physics::flag_free_surface_divergence(s, pairs, rho, rho0, 1.5, 0.5, flag), 1);
  EXPECT_TRUE(flag[alone]);
  const int top_middle = block + 5 * 10 + 5, inside = block + 2 * 10 + 5;
  EXPECT_FALSE(flag[top_middle]);
  EXPECT_FALSE(flag[inside]);
  for (int k = 0; k < block; ++k) EXPECT_FALSE(flag[k]) << "wall particle " << k;
  // Off (a limit of 0): nothing.
  std::vector<char> none(n, 0);
  EXPECT_EQ(sph::physics::flag_free_surface_divergence(s, pairs, rho, rho0, 0.0, 0.0, none), 0);
  // The alone criterion by itself (FSDIVR 0) flags the same particle.
  EXPECT_EQ(sph::physics::flag_free_surface_divergence(s, pairs, rho, rho0, 0.0, 0.5, none), 1);
  EXPECT_TRUE(none[alone]);
}
