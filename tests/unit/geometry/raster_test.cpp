// Elevation rasters: bilinear sampling between cell centres and section profiles.
#include "sph/geometry/raster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sph/core/error.h"

namespace g = sph::geometry;

namespace {
// z = 2 x + 3 y on 5 x 4 cells of 10 m, north up, top-left corner at (100, 540).
g::Raster plane() {
  g::Raster r;
  r.cols = 5;
  r.rows = 4;
  r.x0 = 100;
  r.y0 = 540;
  r.cell_x = 10;
  r.cell_y = -10;
  for (int row = 0; row < r.rows; ++row)
    for (int col = 0; col < r.cols; ++col)
      r.z.push_back(2 * r.centre_x(col) + 3 * r.centre_y(row));
  return r;
}
}  // namespace

TEST(Raster, BilinearSamplingIsExactOnAPlane) {
  const g::Raster r = plane();
  EXPECT_NEAR(g::sample(r, 105, 535), 2 * 105 + 3 * 535, 1e-9);  // a centre
  EXPECT_NEAR(g::sample(r, 123.4, 511.1), 2 * 123.4 + 3 * 511.1, 1e-9);
  EXPECT_TRUE(std::isnan(g::sample(r, 101, 520)));  // outside the centres' hull
}

TEST(Raster, NoDataNeighboursGiveNaNExceptWithZeroWeight) {
  g::Raster r = plane();
  r.z[1] = std::numeric_limits<double>::quiet_NaN();  // cell (1, 0), centre (115, 535)
  EXPECT_TRUE(std::isnan(g::sample(r, 110, 530)));
  EXPECT_FALSE(std::isnan(g::sample(r, 105, 520)));  // its weight is zero here
}

TEST(Raster, SectionProfileSamplesAlongTheLineAndDropsCollinearPoints) {
  const g::Raster r = plane();
  const auto prof = g::section_profile(r, {105, 515}, {145, 515}, 10);
  // The plane is linear along the line: only the end points remain.
  ASSERT_EQ(prof.size(), 2u);
  EXPECT_NEAR(prof[0].x, 0, 1e-12);
  EXPECT_NEAR(prof[1].x, 40, 1e-12);
  EXPECT_NEAR(prof[1].y, 2 * 145 + 3 * 515, 1e-9);
  EXPECT_THROW(g::section_profile(r, {105, 515}, {160, 515}, 10), sph::InputError);
}
