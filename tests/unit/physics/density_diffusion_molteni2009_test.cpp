// delta-SPH density diffusion: conserves mass, vanishes on a uniform and on a hydrostatic
// density, and smooths a checkerboard.
#include "sph/physics/density_diffusion_molteni2009.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.h"
#include "sph/neighbors/cell_search.h"

namespace nb = sph::neighbors;
namespace kn = sph::kernels;
namespace ph = sph::physics;

namespace {
struct Block {
  sph::ParticleSet s;
  nb::PairList pairs;
  ph::DensityDiffusion dd;
};
Block block(int n, double dx) {
  Block b;
  b.s = sph::test::material_set(sph::test::square_lattice(n, n, dx), sph::Mode::Water,
                                1000.0 * dx * dx, 1000.0);
  kn::Kernel2 k;
  kn::make_kernel("bspline", 1.2 * dx, k);
  nb::NeighborRows rows;
  nb::cell_search(b.s.x, kn::support_of(k), rows);
  nb::build_pairs(b.s.x, rows, k, b.pairs);
  b.dd = {0.1, 1.2 * dx, 20.0, 1000.0, {0.0, -9.8}};
  return b;
}
}  // namespace

TEST(DensityDiffusion, NothingOnAUniformOrHydrostaticDensity) {
  Block b = block(15, 0.01);
  // Without gravity a uniform density is at rest.
  b.dd.g = {0.0, 0.0};
  std::vector<double> d(b.s.size(), 0.0);
  ph::add_density_diffusion(b.dd, b.s, b.pairs, b.s.rho, d);
  for (double v : d) EXPECT_EQ(v, 0.0);
  // Under gravity the uniform density is not hydrostatic: the term builds the gradient up...
  b.dd.g = {0.0, -9.8};
  ph::add_density_diffusion(b.dd, b.s, b.pairs, b.s.rho, d);
  const int top = 14 * 15 + 7, bottom = 7;
  EXPECT_LT(d[top], 0.0);
  EXPECT_GT(d[bottom], 0.0);
  // ... and leaves the hydrostatic density, rho0 + rho0 g.x / c0^2, as it is.
  for (int i = 0; i < b.s.size(); ++i)
    b.s.rho[i] = 1000.0 + 1000.0 * sph::dot(b.dd.g, b.s.x[i]) / (20.0 * 20.0);
  d.assign(b.s.size(), 0.0);
  ph::add_density_diffusion(b.dd, b.s, b.pairs, b.s.rho, d);
  for (double v : d) EXPECT_NEAR(v, 0.0, 1e-9);
}

TEST(DensityDiffusion, ConservesMassAndSmoothsACheckerboard) {
  Block b = block(15, 0.01);
  const int n = 15;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) b.s.rho[j * n + i] = ((i + j) % 2) ? 1010.0 : 990.0;
  std::vector<double> d(b.s.size(), 0.0);
  ph::add_density_diffusion(b.dd, b.s, b.pairs, b.s.rho, d);
  double mass_rate = 0.0, scale = 0.0;
  for (int i = 0; i < b.s.size(); ++i) {
    mass_rate += b.s.m[i] / b.s.rho[i] * d[i];
    scale += std::abs(b.s.m[i] / b.s.rho[i] * d[i]);
  }
  EXPECT_LT(std::abs(mass_rate), 1e-12 * scale);
  // The dense sites lose density, the light ones gain it.
  const int centre = (n / 2) * n + n / 2;  // (7 + 7) even: 990
  EXPECT_GT(d[centre], 0.0);
  EXPECT_LT(d[centre + 1], 0.0);
}
