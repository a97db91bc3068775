// Particle shifting (Lind et al. 2012): on a disturbed lattice sheared by a linear velocity
// field, each shifted particle's velocity follows it by the Taylor step, so that it keeps
// sampling the same field at its new place (to round-off inside the block and on its faces,
// where the corrected gradient is exact for a linear field; at the four corners, a quarter of
// the support, its guard can keep the plain sum); without the step it keeps its old velocity. A block moving as a whole is shifted but keeps its velocity either way.
#include "sph/physics/particle_shifting_lind2012.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.h"

namespace nb = sph::neighbors;

namespace {

struct Sheared {
  sph::ParticleSetOf<2> s;
  nb::PairList pairs;
  double w_dx = 0.0;
};

// A 12 x 12 block at spacing dx, each particle moved off the lattice by up to 0.2 dx (a
// fixed pattern), with v = (v0 + gamma y, 0.1 x).
Sheared sheared_block(double dx, double gamma, double v0) {
  Sheared b;
  std::vector<sph::Vec2> x = sph::test::square_lattice(12, 12, dx);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i].x += 0.2 * dx * std::sin(1.7 * static_cast<double>(i));
    x[i].y += 0.2 * dx * std::cos(2.3 * static_cast<double>(i));
  }
  b.s = sph::test::material_set(x, sph::Mode::Bingham, 1000 * dx * dx, 1000.0);
  for (int i = 0; i < b.s.size(); ++i) b.s.v[i] = {v0 + gamma * b.s.x[i].y, 0.1 * b.s.x[i].x};
  const sph::kernels::Kernel2 kernel = sph::kernels::BSpline<2>(1.2 * dx);
  nb::NeighborRows rows;
  nb::cell_search(b.s.x, sph::kernels::support_of(kernel), rows);
  nb::build_pairs(b.s.x, rows, kernel, b.pairs);
  b.w_dx = sph::kernels::BSpline<2>(1.2 * dx).W(dx);
  return b;
}

}  // namespace

TEST(ParticleShifting, AShiftedParticleCarriesTheVelocityOfItsNewPlace) {
  const double dx = 0.01, gamma = 2.0, v0 = 0.5, dt = 0.01;
  for (const bool correct : {true, false}) {
    Sheared b = sheared_block(dx, gamma, v0);
    const std::vector<sph::Vec2> x0 = b.s.x, vold = b.s.v;
    sph::physics::ShiftWork<2> work;
    const double largest = sph::physics::shift_particles(b.s, b.pairs, b.s.rho, b.s.free_surface,
                                                         16.0, 1.2 * dx, dx, dt, b.w_dx, correct, work);
    ASSERT_GT(largest, 0.01 * dx);   // the disturbed lattice is shifted
    double off_new = 0.0, off_old = 0.0, moved = 0.0;
    for (int i = 0; i < b.s.size(); ++i) {
      const sph::Vec2 want{v0 + gamma * b.s.x[i].y, 0.1 * b.s.x[i].x};   // the field at the new place
      const int col = i % 12, row = i / 12;
      const bool corner = (col == 0 || col == 11) && (row == 0 || row == 11);
      if (!corner) off_new = std::max(off_new, sph::norm(b.s.v[i] - want));
      off_old = std::max(off_old, sph::norm(b.s.v[i] - vold[i]));
      moved = std::max(moved, sph::norm(b.s.x[i] - x0[i]));
    }
    EXPECT_NEAR(moved, largest, 1e-15);
    if (correct) {
      EXPECT_LT(off_new, 1e-12) << "the Taylor step samples the linear field at the new place";
      EXPECT_GT(off_old, 0.1 * gamma * largest);
    } else {
      EXPECT_EQ(off_old, 0.0) << "without the step the velocity is kept";
      EXPECT_GT(off_new, 0.1 * gamma * largest);
    }
  }
}

TEST(ParticleShifting, ABlockMovingAsAWholeKeepsItsVelocity) {
  const double dx = 0.01;
  Sheared b = sheared_block(dx, 0.0, 0.5);
  for (int i = 0; i < b.s.size(); ++i) b.s.v[i] = {0.5, -0.2};
  sph::physics::ShiftWork<2> work;
  ASSERT_GT(sph::physics::shift_particles(b.s, b.pairs, b.s.rho, b.s.free_surface, 16.0, 1.2 * dx,
                                          dx, 0.01, b.w_dx, true, work),
            0.0);
  for (const sph::Vec2& v : b.s.v) {
    EXPECT_NEAR(v.x, 0.5, 1e-15);
    EXPECT_NEAR(v.y, -0.2, 1e-15);
  }
}
