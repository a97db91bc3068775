// The deposit measures of the Bingham validations: the surface height by columns, straight and
// folded about a symmetry line (validate_soil yield-slump and heap).
#include "sph/analysis/bingham.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace a = sph::analysis;

namespace {

// A triangle of lattice particles, base [-0.5, 0.5] on y = 0, apex 0.2 m at x = 0, spacing dx:
// the particle centres at (i + 1/2) dx, kept where they lie under the slopes.
std::vector<sph::Vec2> triangle(double dx, double shift = 0.0) {
  std::vector<sph::Vec2> x;
  for (double px = -0.5 + 0.5 * dx; px < 0.5; px += dx)
    for (double py = 0.5 * dx; py < 0.2 * (1.0 - std::abs(px) / 0.5); py += dx)
      x.push_back({px + shift, py});
  return x;
}

}  // namespace

TEST(ColumnHeights, EachColumnReadsItsTopParticlePlusHalfASpacing) {
  const double dx = 0.01;
  const std::vector<sph::Vec2> x = {{0.005, 0.005}, {0.005, 0.015}, {0.015, 0.005}, {0.035, 0.105}};
  const auto h = a::column_heights(x, 0.0, dx, 5, 0.0);
  ASSERT_EQ(h.size(), 5u);
  EXPECT_DOUBLE_EQ(h[0], 0.02);
  EXPECT_DOUBLE_EQ(h[1], 0.01);
  EXPECT_DOUBLE_EQ(h[2], 0.0);   // empty
  EXPECT_NEAR(h[3], 0.11, 1e-12);
  EXPECT_DOUBLE_EQ(h[4], 0.0);
  // The bed level shifts every height; columns outside [x0, x0 + 5 dx) are left out.
  const auto hb = a::column_heights(x, 0.0, dx, 5, 0.005);
  EXPECT_DOUBLE_EQ(hb[0], 0.015);
}

TEST(ColumnHeights, AFoldedSymmetricHeapReadsItsSlopeFromTheCentre) {
  const double dx = 0.01;
  for (double xc : {0.0, 0.3}) {
    const auto h = a::folded_column_heights(triangle(dx, xc), xc, dx, 50, 0.0);
    // Column c holds the particles at |x - xc| = (c + 1/2) dx, under the slope 0.2 (1 - 2|x|):
    // its top particle lies within a spacing below the slope, and the heights fall outwards.
    for (int c = 0; c < 50; ++c) {
      const double slope = 0.2 * (1.0 - (c + 0.5) * dx / 0.5);
      EXPECT_LE(h[c], slope + 0.5 * dx + 1e-12) << c;
      EXPECT_GE(h[c], slope - 0.5 * dx - 1e-12) << c;
      if (c > 0) {
        EXPECT_LE(h[c], h[c - 1] + 1e-12) << c;
      }
    }
  }
  // A heap leaning to one side reads its higher side in every column.
  std::vector<sph::Vec2> lean = triangle(dx);
  lean.push_back({-0.205, 0.3});
  EXPECT_DOUBLE_EQ(a::folded_column_heights(lean, 0.0, dx, 50, 0.0)[20], 0.305);
}
