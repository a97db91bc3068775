// The spacing of a particle set given without one: the median nearest-neighbour distance.
#include "sph/geometry/lattice_spacing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

TEST(LatticeSpacing, SquareLatticeGivesItsSpacing) {
  std::vector<sph::Vec2> x;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 25; ++j) x.push_back({(i + 0.5) * 0.004, (j + 0.5) * 0.004});
  const auto e = sph::geometry::lattice_spacing(x);
  EXPECT_NEAR(e.spacing, 0.004, 1e-15);
  EXPECT_EQ(e.off_lattice, 0.0);
}

TEST(LatticeSpacing, SparseAndDenseRegionsTakeTheMedian) {
  // A 30 x 30 lattice of 1 cm with four far particles (their neighbours metres away): the
  // ring search reaches them, and they count as off the lattice.
  std::vector<sph::Vec2> x;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) x.push_back({i * 0.01, j * 0.01});
  for (int k = 0; k < 4; ++k) x.push_back({5.0 + 2.0 * k, 3.0});
  const auto e = sph::geometry::lattice_spacing(x);
  EXPECT_NEAR(e.spacing, 0.01, 1e-15);
  EXPECT_NEAR(e.off_lattice, 4.0 / x.size(), 1e-12);
}

TEST(LatticeSpacing, DisorderedSetIsReportedOffTheLattice) {
  std::vector<sph::Vec2> x;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      x.push_back({i * 0.01 + 0.003 * std::sin(7.0 * i + 3.0 * j), j * 0.01 + 0.003 * std::cos(5.0 * i * j)});
  EXPECT_GT(sph::geometry::lattice_spacing(x).off_lattice, 0.1);
}

TEST(LatticeSpacing, TooFewOrCoincidentPointsAreRefused) {
  EXPECT_THROW(sph::geometry::lattice_spacing({{0, 0}}), std::invalid_argument);
  EXPECT_THROW(sph::geometry::lattice_spacing({{1, 1}, {1, 1}}), std::invalid_argument);
}
