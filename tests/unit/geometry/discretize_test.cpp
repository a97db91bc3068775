// Scene -> particles for the dam-break scene of data/.
#include "sph/geometry/discretize.h"
#include "sph/io/scene_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../test_support.h"

namespace g = sph::geometry;

TEST(Discretize, DamBreakScene) {
  const auto scene = sph::io::read_scene(GEOSPH_SOURCE_DIR "/data/dambreak/scene.txt");
  const g::Discretization d = g::discretize(scene);
  const sph::ParticleSet& s = d.particles;
  ASSERT_EQ(d.material_counts.size(), 1u);
  EXPECT_EQ(d.material_counts[0], std::make_pair(1, 800));
  EXPECT_EQ(s.material_count(), 800);
  EXPECT_EQ(d.boundary_count, s.size() - 800);
  EXPECT_EQ(d.boundary_count, 242 + 246 + 250);  // see boundary_layers_test
  EXPECT_EQ(d.params.particle_count, s.size());
  EXPECT_EQ(d.params.mode, sph::Mode::Water);
  EXPECT_DOUBLE_EQ(d.params.spacing, 0.005);
  EXPECT_DOUBLE_EQ(d.params.smoothing_length, 1.2 * 0.005);  // default ratio
  for (int i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s.id[i], i + 1);
    EXPECT_EQ(s.is_boundary(i), i >= 800) << i;  // material first
    if (s.is_boundary(i)) {
      EXPECT_EQ(s.pnbf[i], sph::kFixedXY);
      EXPECT_NEAR(sph::norm(s.normal[i]), 1.0, 1e-12);
    } else {
      EXPECT_EQ(s.pmat[i], 1);
      EXPECT_EQ(s.pnbf[i], sph::kFree);
    }
  }
  // Top-left material particle first, bottom-right last of the material.
  EXPECT_NEAR(s.x[0].x, 0.0025, 1e-12);
  EXPECT_NEAR(s.x[0].y, 0.1975, 1e-12);
  EXPECT_NEAR(s.x[799].x, 0.0975, 1e-12);
  EXPECT_NEAR(s.x[799].y, 0.0025, 1e-12);
  // "track toe 0.1 0.0" -> the bottom-right particle (800), "track top 0.0 0.2" -> the first.
  ASSERT_EQ(d.params.tracks.size(), 2u);
  EXPECT_EQ(d.params.tracks[0].label, "toe");
  EXPECT_EQ(d.params.tracks[0].id, 800);
  EXPECT_EQ(d.params.tracks[1].label, "top");
  EXPECT_EQ(d.params.tracks[1].id, 1);
  EXPECT_TRUE(d.params.gauges.empty());
}

TEST(Discretize, RejectsBadScenes) {
  const std::string head =
      "mode water\ndensity 1000\nsteps 10\ndt 1e-3\nspacing 0.01\n"
      "boundary floor\n 0 0\n 1 0\nend\n";
  // A contour below the floor line overlaps the boundary layers.
  EXPECT_INPUT_ERROR(
      g::discretize(sph::io::parse_scene("s.txt", head + "material 1\n 0 -0.1\n 0.2 -0.1\n"
                                                          " 0.2 0.1\n 0 0.1\nend\n")),
      "s.txt:10", "material");
  // A contour smaller than a spacing holds no particle.
  EXPECT_INPUT_ERROR(
      g::discretize(sph::io::parse_scene(
          "s.txt", head + "material 1\n 0.5 0.5\n 0.501 0.5\n 0.501 0.501\nend\n")),
      "s.txt:10", "no lattice point");
  // Tracking a particle id that does not exist.
  EXPECT_INPUT_ERROR(
      g::discretize(sph::io::parse_scene(
          "s.txt", head + "material 1\n 0 0\n 0.1 0\n 0.1 0.1\n 0 0.1\nend\ntrack a id 99999\n")),
      "s.txt:16", "track id");
}

TEST(Discretize, WallsMeetingAtACornerFillItLikeOnePolyline) {
  // A tank drawn as one polyline, and as three (left, bed with a gauge, right with a gauge):
  // the same boundary particles, the corners between the polylines filled.
  const std::string head =
      "mode water\ndensity 1000\nsteps 10\ndt 1e-3\nspacing 0.01\n"
      "material 1 water\n  0 0\n  0.1 0\n  0.1 0.05\n  0 0.05\nend\n";
  sph::test::ScratchDir dir;
  const auto one = g::discretize(sph::io::read_scene(dir.write(
      "one.txt", head + "boundary tank layers 3\n  0 0.1\n  0 0\n  0.1 0\n  0.1 0.1\nend\n")));
  const auto three = g::discretize(sph::io::read_scene(dir.write(
      "three.txt", head + "boundary left layers 3\n  0 0.1\n  0 0\nend\n"
                          "boundary bed layers 3 gauge bed\n  0 0\n  0.1 0\nend\n"
                          "boundary right layers 3 gauge right\n  0.1 0\n  0.1 0.1\nend\n")));
  auto boundary = [](const g::Discretization& d) {
    std::vector<std::pair<long, long>> xs;
    for (int i = 0; i < d.particles.size(); ++i)
      if (d.particles.is_boundary(i))
        xs.push_back({std::lround(d.particles.x[i].x * 1e6), std::lround(d.particles.x[i].y * 1e6)});
    std::sort(xs.begin(), xs.end());
    return xs;
  };
  EXPECT_EQ(boundary(one), boundary(three));
  EXPECT_EQ(three.params.gauges, (std::vector<std::string>{"bed", "right"}));
  // The corner square below-right of the tank (3 x 3 particles) exists in both.
  int corner = 0;
  for (int i = 0; i < three.particles.size(); ++i)
    if (three.particles.x[i].x > 0.1 && three.particles.x[i].y < 0.0) ++corner;
  EXPECT_EQ(corner, 9);
}
