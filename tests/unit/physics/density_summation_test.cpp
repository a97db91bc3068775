// Density by summation (eq. 2.51) and its normalised form (eq. 2.52) on a square lattice.
#include "sph/physics/density_summation.h"

#include <gtest/gtest.h>

#include "../test_support.h"

namespace nb = sph::neighbors;
namespace kn = sph::kernels;

namespace {
struct Lattice {
  std::vector<sph::Vec2> x;
  nb::PairList pairs;
};
Lattice lattice(int n, double dx, const kn::Kernel2& kernel) {
  Lattice l;
  l.x = sph::test::square_lattice(n, n, dx);
  nb::NeighborRows rows;
  nb::cell_search(l.x, kn::support_of(kernel), rows);
  nb::build_pairs(l.x, rows, kernel, l.pairs);
  return l;
}
}  // namespace

TEST(DensitySummation, InteriorLatticeParticleHasReferenceDensity) {
  const double dx = 0.005, rho0 = 1000.0;
  for (const char* name : {"bspline", "cubic", "gauss", "supergauss"}) {
    kn::Kernel2 kernel;
    ASSERT_TRUE(kn::make_kernel(name, 1.2 * dx, kernel));
    const int n = 21;
    const Lattice l = lattice(n, dx, kernel);
    const double n0 = sph::physics::lattice_number_density(kernel, dx);
    EXPECT_NEAR(n0 * dx * dx, 1.0, 0.03) << name;  // see kernels_test
    std::vector<double> m(l.x.size(), rho0 / n0), rho;
    sph::physics::density_summation(l.pairs, m, rho);
    const int centre = (n / 2) * n + n / 2;
    EXPECT_NEAR(rho[centre], rho0, 1e-12 * rho0) << name;
    // A truncated support sums to less: the corner (a quarter of the support filled, plus
    // the self term and the two half rows on the axes) less than an edge particle (half).
    const int edge = n / 2;
    EXPECT_GT(rho[0], 0.25 * rho0) << name;
    EXPECT_LT(rho[0], rho[edge]) << name;
    EXPECT_LT(rho[edge], 0.9 * rho0) << name;
  }
}

TEST(DensitySummation, NormalisedFormRestoresTruncatedSupport) {
  const double dx = 0.01, rho0 = 1000.0;
  const kn::Kernel2 kernel = kn::BSpline<2>(1.2 * dx);
  const Lattice l = lattice(9, dx, kernel);
  std::vector<double> m(l.x.size(), rho0 * dx * dx), old(l.x.size(), rho0), rho;
  sph::physics::density_summation_normalised(l.pairs, m, old, rho);
  for (double r : rho) EXPECT_NEAR(r, rho0, 1e-12 * rho0);  // corners included
}

// The summation among flagged partners: a flagged row with no unflagged partner has the bits of
// the whole summation; a row next to unflagged ones has less; unflagged rows are untouched.
TEST(DensitySummation, AmongFlaggedPartnersMatchesTheWholeSumWhereNoOtherIsNear) {
  const double dx = 0.01, rho0 = 1000.0;
  const kn::Kernel2 kernel = kn::BSpline<2>(1.3 * dx);
  const int n = 15;
  const Lattice l = lattice(n, dx, kernel);
  // The bottom row's first three flagged off ("material"), the rest flagged ("walls").
  std::vector<char> among(l.x.size(), 1);
  for (int a = 0; a < 3; ++a) among[a] = 0;
  std::vector<double> m(l.x.size(), rho0 * dx * dx), whole, part(l.x.size(), -1.0);
  sph::physics::density_summation(l.pairs, m, whole);
  sph::physics::density_summation_among(l.pairs, m, among, part);
  const double reach = kn::support_of(kernel);
  int far = 0, near = 0;
  for (std::size_t i = 0; i < l.x.size(); ++i) {
    if (!among[i]) {
      EXPECT_EQ(part[i], -1.0);
      continue;
    }
    bool touches = false;
    for (int a = 0; a < 3; ++a) touches = touches || sph::norm(l.x[i] - l.x[a]) < reach;
    if (touches) {
      EXPECT_LT(part[i], whole[i]) << i;
      ++near;
    } else {
      EXPECT_EQ(part[i], whole[i]) << i;   // bit for bit
      ++far;
    }
  }
  EXPECT_GT(near, 3);
  EXPECT_GT(far, 150);
}
