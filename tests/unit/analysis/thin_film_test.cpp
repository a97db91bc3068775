// The lubrication reference of the tilted-layer validation: a level layer stays, volume is
// kept, the surface ends level in the turned gravity, and the early flow is the Nusselt film.
#include "sph/analysis/thin_film.h"

#include <gtest/gtest.h>

#include <cmath>

namespace a = sph::analysis;

namespace {
a::ThinFilmBox box(double gx, double gz) {
  a::ThinFilmBox b;
  b.length = 2.92;
  b.depth = 0.32;
  b.density = 1800;
  b.viscosity = 2100;
  b.force = [gx, gz](double, double& x, double& z) { x = gx; z = gz; };
  b.cells = 146;
  return b;
}
double volume(const a::ThinFilm& f) {
  double v = 0;
  for (int i = 0; i < f.cells(); ++i) v += f.height((i + 0.5) * f.cell_size()) * f.cell_size();
  return v;
}
}  // namespace

TEST(ThinFilm, ALevelLayerStaysAtRest) {
  a::ThinFilm f(box(0.0, -9.8));
  std::vector<a::ThinFilmPoint> pts{{1.0, 0.2}};
  f.advance_to(5.0, pts);
  EXPECT_DOUBLE_EQ(f.height(0.01), 0.32);
  EXPECT_DOUBLE_EQ(pts[0].x, 1.0);
  EXPECT_DOUBLE_EQ(pts[0].z, 0.2);
}

TEST(ThinFilm, TiltedLayerKeepsItsVolumeAndEndsLevelInTheTurnedGravity) {
  const double th = std::atan(0.042);
  a::ThinFilm f(box(9.8 * std::sin(th), -9.8 * std::cos(th)));
  const double v0 = volume(f);
  std::vector<a::ThinFilmPoint> none;
  f.advance_to(200.0, none);
  EXPECT_NEAR(volume(f), v0, 1e-12 * v0);
  // Level: slope tan(theta) in the container's frame, the mean depth at mid-length.
  const double slope = (f.height(2.5) - f.height(0.4)) / 2.1;
  EXPECT_NEAR(slope, 0.042, 1e-4);
  EXPECT_NEAR(f.height(1.46), 0.32, 1e-4);
}

TEST(ThinFilm, EarlyFlowAtMidLengthIsTheNusseltFilm) {
  const double th = std::atan(0.042), g = 9.8;
  a::ThinFilm f(box(g * std::sin(th), -g * std::cos(th)));
  std::vector<a::ThinFilmPoint> pts{{1.46, 0.32}};
  f.advance_to(0.01, pts);
  double u, w;
  f.velocity(1.46, 0.32, u, w);
  // Surface speed rho g sin(theta) h^2 / (2 eta) of a uniform film, far from the end walls.
  const double us = 1800 * g * std::sin(th) * 0.32 * 0.32 / (2 * 2100);
  EXPECT_NEAR(u, us, 1e-3 * us);
  EXPECT_NEAR(w, 0.0, 1e-6 * us);
  EXPECT_NEAR(pts[0].x - 1.46, us * 0.01, 1e-3 * us * 0.01);
}
