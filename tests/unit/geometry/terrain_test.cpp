// Terrain sections: profile elevation, the release contour between the profile and a sliding
// surface, the bed it leaves, and release zones found from a sampled sliding surface.
#include "sph/geometry/terrain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sph/core/error.h"

using sph::Vec2;
namespace g = sph::geometry;

namespace {
g::TerrainSpec hill() {
  g::TerrainSpec t;
  t.profile = {{0, 40}, {40, 20}, {60, 20}, {100, 0}, {200, 0}};
  return t;
}
g::ReleaseSpec slab() {
  g::ReleaseSpec r;
  r.line = 7;
  r.surface = {{20, 30}, {40, 14}, {60, 14}, {70, 15}};
  return r;
}
}  // namespace

TEST(Terrain, ProfileElevationIsLinearAndNaNOutside) {
  const auto t = hill();
  EXPECT_DOUBLE_EQ(g::profile_elevation(t.profile, 20), 30);
  EXPECT_DOUBLE_EQ(g::profile_elevation(t.profile, 80), 10);
  EXPECT_TRUE(std::isnan(g::profile_elevation(t.profile, -1)));
  EXPECT_TRUE(std::isnan(g::profile_elevation(t.profile, 201)));
}

TEST(Terrain, ReleaseContourEnclosesTheAreaBetweenProfileAndSurface) {
  const g::Polygon c = g::release_contour(hill(), slab(), 0.5, "scene");
  // Profile above minus the surface below, by trapezoids from x 20 to 70.
  const double above = 0.5 * (30 + 20) * 20 + 20 * 20 + 0.5 * (20 + 15) * 10;
  const double below = 0.5 * (30 + 14) * 20 + 14 * 20 + 0.5 * (14 + 15) * 10;
  EXPECT_NEAR(std::abs(g::signed_area(c)), above - below, 1e-9);
}

TEST(Terrain, BedFollowsTheSlidingSurfaceBetweenItsEnds) {
  const auto bed = g::bed_profile(hill(), {slab()}, 0.5, "scene");
  EXPECT_DOUBLE_EQ(g::profile_elevation(bed, 10), 35);   // terrain before the release
  EXPECT_DOUBLE_EQ(g::profile_elevation(bed, 50), 14);   // the sliding surface
  EXPECT_DOUBLE_EQ(g::profile_elevation(bed, 150), 0);   // terrain after it
  for (std::size_t k = 1; k < bed.size(); ++k) EXPECT_GT(bed[k].x, bed[k - 1].x);
}

TEST(Terrain, SurfaceAboveTheTerrainOrOffItIsRefusedNamingTheLine) {
  auto r = slab();
  r.surface[1].y = 24;  // above the terrain (20) at x 40
  try {
    g::release_contour(hill(), r, 0.5, "scene");
    FAIL() << "accepted";
  } catch (const sph::InputError& e) {
    EXPECT_EQ(e.where().line, 7);
    EXPECT_NE(std::string(e.what()).find("above the terrain"), std::string::npos);
  }
  r = slab();
  r.surface[0].y = 25;  // 5 m below the terrain at its start
  EXPECT_THROW(g::release_contour(hill(), r, 0.5, "scene"), sph::InputError);
  r.surface[0].y = 29.8;  // within the snap: moved onto the terrain
  EXPECT_NO_THROW(g::release_contour(hill(), r, 0.5, "scene"));
  r = slab();
  r.surface.back().x = 250;  // beyond the terrain
  EXPECT_THROW(g::release_contour(hill(), r, 0.5, "scene"), sph::InputError);
}

TEST(Terrain, OverlappingReleasesAreRefused) {
  auto a = slab(), b = slab();
  b.line = 12;
  EXPECT_THROW(g::bed_profile(hill(), {a, b}, 0.5, "scene"), sph::InputError);
}

TEST(Terrain, ReleasesBelowASampledSurfaceAreItsStretchesUnderTheProfile) {
  const auto t = hill();
  std::vector<Vec2> s;
  for (int x = 0; x <= 200; x += 10) {
    double z = g::profile_elevation(t.profile, x);
    if (x >= 30 && x <= 50) z -= 5;    // one zone
    if (x >= 120 && x <= 130) z -= 2;  // another
    s.push_back({double(x), z});
  }
  const auto zones = g::releases_below(t.profile, s, 1e-6, 3, "slab", 9, "scene");
  ASSERT_EQ(zones.size(), 2u);
  EXPECT_DOUBLE_EQ(zones[0].surface.front().x, 20);
  EXPECT_DOUBLE_EQ(zones[0].surface.back().x, 60);
  EXPECT_EQ(zones[1].id, 3);
  // No data inside a zone: refused.
  s[4].y = std::numeric_limits<double>::quiet_NaN();  // x 40
  s[3].y -= 0;
  auto holed = s;
  holed[3].y = g::profile_elevation(t.profile, 30) - 5;
  holed[5].y = g::profile_elevation(t.profile, 50) - 5;
  EXPECT_THROW(g::releases_below(t.profile, holed, 1e-6, 3, "slab", 9, "scene"), sph::InputError);
  // Above the profile: refused.
  auto above = s;
  above[4].y = 100;
  EXPECT_THROW(g::releases_below(t.profile, above, 1e-6, 3, "slab", 9, "scene"), sph::InputError);
}

// A profile extruded across y: cell centres on the profile's stations from its first, rows
// from y = 0 to the width, each column at the profile's elevation.
TEST(ExtrudedRaster, CentresOnTheStationsAndTheProfilesElevation) {
  const std::vector<sph::Vec2> profile = {{-0.1, 0.5}, {0.3, 0.1}, {1.0, 0.1}};
  const sph::geometry::Raster r = sph::geometry::extruded_raster(profile, 0.05, 0.2);
  EXPECT_EQ(r.cols, 23);   // -0.1 .. 1.0 every 0.05
  EXPECT_EQ(r.rows, 4);
  EXPECT_NEAR(r.centre_x(0), -0.1, 1e-12);
  EXPECT_NEAR(r.centre_x(r.cols - 1), 1.0, 1e-12);
  EXPECT_NEAR(r.centre_y(0), 0.175, 1e-12);
  EXPECT_NEAR(r.centre_y(r.rows - 1), 0.025, 1e-12);
  for (int row = 0; row < r.rows; ++row) {
    EXPECT_NEAR(r.value(0, row), 0.5, 1e-12);
    EXPECT_NEAR(r.value(4, row), 0.3, 1e-12);   // x = 0.1, halfway down the slope
    EXPECT_NEAR(r.value(r.cols - 1, row), 0.1, 1e-12);
  }
  EXPECT_NEAR(sph::geometry::sample(r, 0.1, 0.1), 0.3, 1e-12);
}
