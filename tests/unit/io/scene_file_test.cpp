// Scene files: the dam-break scene of data/ and rejection of bad scenes with their line.
#include "sph/io/scene_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "../test_support.h"
#include "sph/geometry/discretize.h"
#include "sph/geometry/extrude.h"

namespace {
// Lines 1-5.
const std::string kHead = "mode water\ndensity 1000\nsteps 10\ndt 1e-3\nspacing 0.01\n";
sph::io::Scene parse(const std::string& text) { return sph::io::parse_scene("s.txt", text); }
}  // namespace

TEST(SceneFile, DamBreakScene) {
  const auto sc = sph::io::read_scene(GEOSPH_SOURCE_DIR "/data/dambreak/scene.txt");
  EXPECT_EQ(sc.params.mode, sph::Mode::Water);
  EXPECT_DOUBLE_EQ(sc.params.density, 1000.0);   // book Table 4.1
  EXPECT_DOUBLE_EQ(sc.params.viscosity, 1.7e-3);
  EXPECT_DOUBLE_EQ(sc.params.gy, -9.8);
  EXPECT_DOUBLE_EQ(sc.params.spacing, 0.005);
  EXPECT_DOUBLE_EQ(sc.params.dt, 5e-4);
  EXPECT_EQ(sc.params.steps, 600);
  EXPECT_DOUBLE_EQ(sc.params.smoothing_length, sph::io::kDefaultSmoothingRatio * 0.005);
  ASSERT_EQ(sc.walls.size(), 1u);
  EXPECT_EQ(sc.walls[0].layers, 3);
  EXPECT_EQ(sc.walls[0].points.size(), 4u);
  EXPECT_FALSE(sc.walls[0].closed);
  ASSERT_EQ(sc.materials.size(), 1u);
  EXPECT_NEAR(std::abs(sph::geometry::signed_area(sc.materials[0].contour)), 0.02, 1e-15);
  ASSERT_EQ(sc.tracks.size(), 2u);
  EXPECT_EQ(sc.tracks[0].label, "toe");
}

TEST(SceneFile, SlopeRotatesGravityAndRatioSetsH) {
  const auto sc = parse(kHead + "slope 30\nsmoothing_ratio 1.5\nmaterial 1\n 0 0\n 1 0\n 1 1\nend\n");
  EXPECT_NEAR(sc.params.gx, 9.8 * 0.5, 1e-12);
  EXPECT_NEAR(sc.params.gy, -9.8 * std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(sc.params.smoothing_length, 0.015, 1e-15);
}

TEST(SceneFile, BadScenesNameTheLine) {
  const std::string mat = "material 1\n 0 0\n 1 0\n 1 1\nend\n";  // lines 6-10 after kHead
  EXPECT_NO_THROW(parse(kHead + mat));
  EXPECT_INPUT_ERROR(parse(kHead + "colour blue\n" + mat), "s.txt:6", "field 'colour'",
                     "unknown scene keyword");
  EXPECT_INPUT_ERROR(parse(kHead + "material 1\n 0 0\n 1 0\n 1 1\n"), "s.txt:6",
                     "not closed by 'end'");
  EXPECT_INPUT_ERROR(parse(kHead + "boundary b\n 0 0\n 1 0\n"), "s.txt:6", "not closed by 'end'");
  EXPECT_INPUT_ERROR(parse(kHead + "material 1\n 0 0\n 1 1\n 1 0\n 0 1\nend\n"), "s.txt:6",
                     "crosses itself");
  EXPECT_INPUT_ERROR(parse(kHead + "material 1\n 0 0\n 1 0\n 2 0\nend\n"), "s.txt:6",
                     "no area");
  EXPECT_INPUT_ERROR(parse(kHead + "material 1\n 0 0\n 1 x\n 1 1\nend\n"), "s.txt:8",
                     "material 1 y");
  EXPECT_INPUT_ERROR(parse(kHead + "material 1\n 0 0\n 1 0 0\n 1 1\nend\n"), "s.txt:8",
                     "expected a point");
  EXPECT_INPUT_ERROR(parse(kHead + "boundary b wiggle\n 0 0\n 1 0\nend\n"), "s.txt:6",
                     "field 'wiggle'");
  EXPECT_INPUT_ERROR(parse(kHead + "boundary b layers 0\n 0 0\n 1 0\nend\n"), "s.txt:6",
                     "field 'layers'");
  EXPECT_INPUT_ERROR(parse(kHead + "mode water\n" + mat), "s.txt:6", "field 'mode'", "given twice");
  EXPECT_INPUT_ERROR(parse(kHead + "dt 2e-3\n" + mat), "s.txt:6", "field 'dt'", "given twice");
  EXPECT_INPUT_ERROR(parse(kHead + mat + "track a 0.5\n"), "s.txt:11", "field 'track'");
  EXPECT_INPUT_ERROR(parse("mode lava\n" + kHead.substr(11) + mat), "s.txt:1", "unknown mode");
  // Missing required fields: the file and the field (there is no line to point at).
  EXPECT_INPUT_ERROR(parse("mode water\ndensity 1000\nsteps 10\nspacing 0.01\n" + mat), "s.txt",
                     "field 'dt'", "missing");
  EXPECT_INPUT_ERROR(parse("density 1000\nsteps 10\ndt 1e-3\nspacing 0.01\n" + mat), "s.txt",
                     "field 'mode'", "missing");
  EXPECT_INPUT_ERROR(parse("mode elastic\n" + kHead.substr(11) + mat), "s.txt", "field 'young'");
  // A keyword of another mode, with the line it is on.
  EXPECT_INPUT_ERROR(parse(kHead + "young 1e6\n" + mat), "s.txt:6", "field 'young'",
                     "does not apply");
  EXPECT_INPUT_ERROR(parse(kHead), "s.txt", "neither boundaries nor materials");
}

// 3D end walls: by default they copy the degree-of-freedom flag of a section wall at rest;
// `side_walls roller` makes them rollers that fix only the velocity across (pnbf 4).
TEST(SceneFile, RollerEndWallsFixOnlyTheVelocityAcross) {
  const std::string body =
      "mode elastic\ndensity 2000\nyoung 1e6\npoisson 0.3\nsteps 10\ndt 1e-4\nspacing 0.01\n"
      "dimension 3\nwidth 0.03\ngravity 0 0 -9.81\n";
  const std::string walls = "boundary floor layers 2\n 0 0\n 0.05 0\nend\n"
                            "material 1\n 0 0\n 0.05 0\n 0.05 0.03\n 0 0.03\nend\n";
  auto end_wall_flags = [&](const std::string& side) {
    const sph::io::Scene sc = parse(body + side + walls);
    const auto d3 = sph::geometry::extrude(sc, sph::geometry::discretize(sc));
    std::set<int> flags;
    for (int i = 0; i < d3.particles.size(); ++i)
      if (d3.particles.is_boundary(i) && std::abs(d3.particles.normal[i].y) > 0.5)
        flags.insert(d3.particles.pnbf[i]);
    return flags;
  };
  EXPECT_EQ(end_wall_flags(""), std::set<int>{sph::kFixedXY});
  EXPECT_EQ(end_wall_flags("side_walls roller\n"), std::set<int>{sph::kFixedAcross});
  EXPECT_INPUT_ERROR(parse(body + "side_walls 2\n" + walls), "s.txt:11", "field 'side_walls'",
                     "roller");
}

// The defaults a water scene resolves by its dimension: 2D takes the projection scheme with the
// position-divergence free surface (FSDIVR 1.5), 3D the weakly compressible scheme; a scene's
// own scheme and free_surface_divr stand.
TEST(SceneFile, WaterDefaultsFollowTheDimension) {
  const std::string mat = "material 1\n 0 0\n 0.05 0\n 0.05 0.03\n 0 0.03\nend\n";
  const std::string water = "mode water\ndensity 1000\nspacing 0.01\nsteps 10\ndt 1e-3\n";
  const std::string three = "dimension 3\nwidth 0.03\ngravity 0 0 -9.81\n";
  auto p2 = parse(water + mat).params;
  EXPECT_EQ(p2.scheme, "projection");
  EXPECT_EQ(p2.free_surface_divr, sph::kDefaultFreeSurfaceDivr2);
  EXPECT_EQ(parse(water + "free_surface_divr 0\n" + mat).params.free_surface_divr, 0.0);
  EXPECT_EQ(parse(water + "scheme weakly-compressible\n" + mat).params.free_surface_divr, 0.0);
  auto p3 = parse(water + three + mat).params;
  EXPECT_EQ(p3.scheme, "weakly-compressible");
  EXPECT_EQ(p3.free_surface_divr, 0.0);
  auto p3p = parse(water + three + "scheme projection\n" + mat).params;
  EXPECT_EQ(p3p.scheme, "projection");
  EXPECT_EQ(p3p.free_surface_divr, 0.0);
  auto pb = parse("mode bingham\ndensity 1800\ncohesion 100\nfriction_angle 0\nspacing 0.01\n"
                  "steps 10\ndt 1e-3\n" + mat).params;
  EXPECT_EQ(pb.free_surface_divr, sph::kDefaultFreeSurfaceDivr2);
}
