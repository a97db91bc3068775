// What boundary particles present to the material: the prescribed velocity in fixed
// components, the material's average in free ones, and (mirror) the no-slip continuation
// through the wall line that keeps the first rows' velocity gradient whole.
#include "sph/physics/solid_boundary.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.h"
#include "sph/kernels/kernels.h"
#include "sph/neighbors/cell_search.h"
#include "sph/physics/velocity_gradient.h"

namespace nb = sph::neighbors;

namespace {

const double kDx = 0.01, kRho = 1000.0;

// A material block 20 x 8 on a floor (y < 0, three layers, pnbf as given), the material
// moving with v = (a y, -e y): a shear and a compression that vanish at the wall line y = 0.
struct Floor {
  sph::ParticleSet s;
  nb::PairList pairs;
  std::vector<sph::Vec2> v_prescribed;
  std::vector<double> rho;
  Floor(int pnbf, double a, double e) {
    std::vector<sph::Vec2> x = sph::test::square_lattice(20, 8, kDx);
    const int material = static_cast<int>(x.size());
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 20; ++i) x.push_back({(i + 0.5) * kDx, -(k + 0.5) * kDx});
    s = sph::test::material_set(x, sph::Mode::Elastic, kRho * kDx * kDx, kRho);
    for (int i = material; i < s.size(); ++i) {
      s.pmat[i] = 0;
      s.pnbf[i] = pnbf;
      s.layer[i] = (i - material) / 20;
      s.normal[i] = {0.0, 1.0};
    }
    for (int i = 0; i < material; ++i) s.v[i] = {a * s.x[i].y, -e * s.x[i].y};
    v_prescribed.assign(s.size(), sph::Vec2{});
    rho.assign(s.size(), kRho);
    const sph::kernels::Kernel2 kernel = sph::kernels::BSpline<2>(1.2 * kDx);
    nb::NeighborRows rows;
    nb::cell_search(s.x, sph::kernels::support_of(kernel), rows);
    nb::build_pairs(s.x, rows, kernel, pairs);
  }
  // The velocity gradient of the material particle in the middle of the first row.
  sph::physics::VelocityGradient first_row_gradient(const std::vector<sph::Vec2>& v_seen) const {
    std::vector<sph::physics::VelocityGradient> L;
    const std::vector<char> corrected(s.size(), 0);
    sph::physics::velocity_gradient(pairs, s.m, rho, v_seen, corrected, L);
    return L[10];
  }
};

}  // namespace

TEST(BoundaryPresentedVelocity, FixedWallPresentsItsVelocityFreeAxesTheMaterialAverage) {
  Floor fixed(sph::kFixedXY, 2.0, 0.5), roller(sph::kFixedY, 2.0, 0.5);
  std::vector<sph::Vec2> seen;
  sph::physics::boundary_presented_velocity(fixed.s, fixed.pairs, fixed.rho, fixed.s.v,
                                            fixed.v_prescribed, seen);
  const int wall = 160 + 10;   // the first wall row, mid-floor
  EXPECT_EQ(seen[wall].x, 0.0);
  EXPECT_EQ(seen[wall].y, 0.0);
  EXPECT_EQ(seen[5].x, fixed.s.v[5].x);   // material particles present their own velocity
  sph::physics::boundary_presented_velocity(roller.s, roller.pairs, roller.rho, roller.s.v,
                                            roller.v_prescribed, seen);
  EXPECT_GT(seen[wall].x, 0.0);   // free along the wall: the material's (positive) average
  EXPECT_EQ(seen[wall].y, 0.0);
}

TEST(BoundaryPresentedVelocity, MirroredWallKeepsTheFirstRowsGradient) {
  const double a = 2.0, e = 0.5;
  Floor f(sph::kFixedXY, a, e);
  std::vector<sph::Vec2> plain, mirrored;
  sph::physics::boundary_presented_velocity(f.s, f.pairs, f.rho, f.s.v, f.v_prescribed, plain);
  sph::physics::boundary_presented_velocity(f.s, f.pairs, f.rho, f.s.v, f.v_prescribed,
                                            mirrored, true);
  // The first wall row presents the opposite of the material above it.
  EXPECT_LT(mirrored[170].x, 0.0);
  EXPECT_GT(mirrored[170].y, 0.0);
  const auto Lp = f.first_row_gradient(plain), Lm = f.first_row_gradient(mirrored);
  // Walls at rest cut the first row's gradient short; the mirror restores it (both within
  // 10 % of the exact dv_x/dy = a, dv_y/dy = -e, the plain one well outside).
  EXPECT_GT(std::abs(Lp.xy - a), 0.2 * a);
  EXPECT_LT(std::abs(Lm.xy - a), 0.1 * a);
  EXPECT_GT(std::abs(Lp.yy + e), 0.2 * e);
  EXPECT_LT(std::abs(Lm.yy + e), 0.1 * e);
}

TEST(BoundaryPresentedVelocity, RollerAcrossAnExtrudedSectionFixesYAlone) {
  // 3D: a plate at y < 0 (pnbf 4, kFixedAcross) under material moving with v = (1, 2, 3).
  const double dx = kDx;
  sph::ParticleSet3 s;
  std::vector<sph::Vec3> x;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 5; ++i)
      for (int k = 0; k < 5; ++k) x.push_back({(i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx});
  const int material = static_cast<int>(x.size());
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 5; ++i)
      for (int k = 0; k < 5; ++k) x.push_back({(i + 0.5) * dx, -(j + 0.5) * dx, (k + 0.5) * dx});
  s.resize_geometry(static_cast<int>(x.size()));
  for (int i = 0; i < s.size(); ++i) {
    s.id[i] = i + 1;
    s.x[i] = x[i];
    s.pmat[i] = i < material ? 1 : 0;
    s.pnbf[i] = i < material ? 0 : sph::kFixedAcross;
    s.normal[i] = i < material ? sph::Vec3{} : sph::Vec3{0.0, 1.0, 0.0};
  }
  s.allocate_state(sph::Mode::Elastic);
  for (int i = 0; i < s.size(); ++i) {
    s.m[i] = kRho * dx * dx * dx;
    s.rho[i] = kRho;
    s.v[i] = i < material ? sph::Vec3{1.0, 2.0, 3.0} : sph::Vec3{};
  }
  const sph::kernels::Kernel3 kernel = sph::kernels::BSpline<3>(1.2 * dx);
  nb::NeighborRows rows;
  nb::cell_search(s.x, sph::kernels::support_of(kernel), rows);
  nb::PairList3 pairs;
  nb::build_pairs(s.x, rows, kernel, pairs);
  const std::vector<double> rho(s.size(), kRho);
  const std::vector<sph::Vec3> prescribed(s.size(), sph::Vec3{});
  std::vector<sph::Vec3> seen;
  sph::physics::boundary_presented_velocity(s, pairs, rho, s.v, prescribed, seen);
  const int plate = material + 12;   // the first plate layer, mid-face
  EXPECT_NEAR(seen[plate].x, 1.0, 1e-12);
  EXPECT_EQ(seen[plate].y, 0.0);
  EXPECT_NEAR(seen[plate].z, 3.0, 1e-12);
  sph::physics::boundary_presented_velocity(s, pairs, rho, s.v, prescribed, seen, true);
  EXPECT_NEAR(seen[plate].y, -2.0, 1e-12);   // mirrored across, still free along
  EXPECT_NEAR(seen[plate].x, 1.0, 1e-12);
}
