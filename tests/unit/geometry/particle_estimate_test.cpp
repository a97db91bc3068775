// The particle count of a scene before it is discretised, against what discretize lays.
#include "sph/geometry/particle_estimate.h"

#include <gtest/gtest.h>

#include "sph/geometry/discretize.h"
#include "sph/geometry/extrude.h"
#include "sph/io/scene_file.h"

TEST(ParticleEstimate, DamBreakWithinTenPercentOfTheDiscretisedCount) {
  const auto scene = sph::io::read_scene(GEOSPH_SOURCE_DIR "/data/dambreak/scene.txt");
  const double n = sph::geometry::estimate_particles(scene);
  const int got = sph::geometry::discretize(scene).particles.size();
  EXPECT_NEAR(n, got, 0.1 * got) << n << " estimated, " << got << " laid";
}

TEST(ParticleEstimate, ThreeDimensionalSceneCountsTheWidth) {
  const auto scene = sph::io::read_scene(GEOSPH_SOURCE_DIR "/data/dambreak-3d/scene.txt");
  const double n = sph::geometry::estimate_particles(scene);
  const int got = sph::geometry::discretize3(scene).particles.size();
  EXPECT_NEAR(n, got, 0.25 * got) << n << " estimated, " << got << " laid";
}
