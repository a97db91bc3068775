// Wall normals and layers derived from the particles alone, against the ones discretize lays
// along the wall polylines of the book's dam break (Table 4.1).
#include "sph/geometry/wall_normals.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sph/geometry/discretize.h"
#include "sph/io/scene_file.h"

TEST(WallNormals, DamBreakTankMatchesDiscretize) {
  const auto scene = sph::io::read_scene(GEOSPH_SOURCE_DIR "/data/dambreak/scene.txt");
  const auto d = sph::geometry::discretize(scene);
  sph::ParticleSet s = d.particles;
  for (int i = 0; i < s.size(); ++i)
    if (s.pmat[i] == 0) s.layer[i] = -1, s.normal[i] = {0.0, 0.0};
  const auto rep = sph::geometry::derive_wall_normals(s, scene.params.spacing);
  EXPECT_EQ(rep.walls, d.boundary_count);
  EXPECT_EQ(rep.layers, 3);
  EXPECT_EQ(rep.unresolved, 0);
  // The corners are a convention (discretize gives a corner particle the normal of one of its
  // two walls, the derivation turns with the row); more than 4 dx from the tank's two bottom
  // corners the normals agree.
  const double dx = scene.params.spacing;
  int walls = 0, same_layer = 0, away = 0, close_normal = 0;
  for (int i = 0; i < s.size(); ++i) {
    if (s.pmat[i] != 0) continue;
    ++walls;
    if (s.layer[i] == d.particles.layer[i]) ++same_layer;
    EXPECT_NEAR(sph::norm(s.normal[i]), 1.0, 1e-12);
    const sph::Vec2 x = s.x[i];
    if (sph::norm(x - sph::Vec2{0.0, 0.0}) < 4 * dx || sph::norm(x - sph::Vec2{0.6, 0.0}) < 4 * dx)
      continue;
    ++away;
    if (sph::dot(s.normal[i], d.particles.normal[i]) > std::cos(0.01)) ++close_normal;
    else ADD_FAILURE() << "normal at (" << x.x << ", " << x.y << "): (" << s.normal[i].x << ", "
                       << s.normal[i].y << ") against (" << d.particles.normal[i].x << ", "
                       << d.particles.normal[i].y << ")";
  }
  EXPECT_EQ(same_layer, walls);
  EXPECT_EQ(close_normal, away);
  EXPECT_GT(away, walls - 70);  // 62 lie near the two corners
}

TEST(WallNormals, SlopedBedPointsAwayFromTheGround) {
  // A bed inclined at 30 degrees under a block of material: the normals of its first row lie
  // within 10 degrees of the bed's normal.
  const double dx = 0.01, a = 30.0 * M_PI / 180.0;
  const sph::Vec2 t{std::cos(a), -std::sin(a)}, nrm{std::sin(a), std::cos(a)};
  sph::ParticleSet s;
  std::vector<std::pair<sph::Vec2, int>> pts;
  for (int i = 0; i < 100; ++i)
    for (int k = 0; k < 3; ++k) pts.push_back({t * ((i + 0.5) * dx) - nrm * ((k + 0.5) * dx), 0});
  for (int i = 40; i < 60; ++i)
    for (int k = 0; k < 10; ++k) pts.push_back({t * ((i + 0.5) * dx) + nrm * ((k + 0.5) * dx), 1});
  s.resize_geometry(static_cast<int>(pts.size()));
  for (std::size_t q = 0; q < pts.size(); ++q) {
    s.x[q] = pts[q].first;
    s.pmat[q] = pts[q].second;
  }
  const auto rep = sph::geometry::derive_wall_normals(s, dx);
  EXPECT_EQ(rep.unresolved, 0);
  EXPECT_EQ(rep.layers, 3);
  for (int i = 5; i < 95; ++i) {  // away from the two ends of the bed
    const int q = 3 * i;            // its first row
    EXPECT_EQ(s.layer[q], 0) << i;
    EXPECT_GT(sph::dot(s.normal[q], nrm), std::cos(10.0 * M_PI / 180.0)) << i;
    EXPECT_EQ(s.layer[q + 2], 2) << i;
  }
}
