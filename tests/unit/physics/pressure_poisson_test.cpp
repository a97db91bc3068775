// Pressure Poisson solve (eqs. 2.45-2.50): symmetric system (reciprocity of the response),
// the Dirichlet condition on free-surface particles, and the solution of a constant source
// on a long strip against the 1D parabola.
#include "sph/physics/pressure_poisson.h"

#include <gtest/gtest.h>

#include <random>

#include "../test_support.h"

namespace nb = sph::neighbors;
namespace kn = sph::kernels;

namespace {
constexpr double kDx = 0.01, kRho = 1000.0, kDt = 1e-3;

struct Problem {
  sph::ParticleSet s;
  nb::PairList pairs;
  std::vector<char> free;
};

// nx x ny lattice (optionally jittered); the outer `ring` rows are flagged free surface.
Problem setup(int nx, int ny, int ring, double jitter) {
  Problem u;
  auto x = sph::test::square_lattice(nx, ny, kDx);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-jitter, jitter);
  for (auto& p : x) p += sph::Vec2{d(rng), d(rng)} * kDx;
  u.s = sph::test::material_set(x, sph::Mode::Water, kRho * kDx * kDx, kRho);
  u.free.assign(x.size(), 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      u.free[j * nx + i] = i < ring || j < ring || i >= nx - ring || j >= ny - ring;
  const kn::Kernel2 kernel = kn::BSpline<2>(1.2 * kDx);
  nb::NeighborRows rows;
  nb::cell_search(x, kn::support_of(kernel), rows);
  nb::build_pairs(x, rows, kernel, u.pairs);
  return u;
}
}  // namespace

TEST(PressurePoisson, ResponseIsReciprocal) {
  // With rho = rho0 (1 + delta e_a) the solution is p = K^-1 b with b proportional to e_a;
  // for a symmetric K the pressure at b due to a source at a equals that at a due to b.
  Problem u = setup(14, 12, 3, 0.15);
  const int a = 5 * 14 + 5, b = 7 * 14 + 9;
  auto response = [&](int src) {
    std::vector<double> rho(u.s.size(), kRho), p(u.s.size(), 0.0);
    rho[src] *= 1 + 1e-9;
    sph::physics::PressurePoisson ppe;
    const std::vector<double> no_divergence;
    sph::physics::PoissonInput in{u.s, u.pairs, rho, u.free, no_divergence, 1.0, kRho, {0, -9.8}, kDt, 1.2 * kDx};
    auto st = ppe.solve(in, 1e-12, 2000, p);
    EXPECT_TRUE(st.converged);
    EXPECT_EQ(st.unknowns, 8 * 6);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (u.free[i]) { EXPECT_EQ(p[i], 0.0); }
    return p;
  };
  const auto pa = response(a), pb = response(b);
  EXPECT_GT(pa[a], 0.0);  // compressed particle: positive pressure
  EXPECT_GT(pa[b], 0.0);
  EXPECT_NEAR(pa[b], pb[a], 1e-6 * pa[b]);
}

TEST(PressurePoisson, ConstantSourceOnStripIsParabolic) {
  // rho* = rho0 (1 - eps) everywhere: lap p = rho0 eps / dt^2 (rho ~ rho0), p = 0 at the
  // free-surface rows. Far from the strip ends the solution is the 1D parabola
  //   p(y) = (rho0 eps / dt^2) / 2 (y - y0)(y - y1) < 0,
  // y0, y1 where the Dirichlet rows start (taken half a spacing into them, +-25%).
  const int nx = 120, ny = 26, ring = 3;
  Problem u = setup(nx, ny, ring, 0.0);
  const double eps = 1e-6;
  std::vector<double> rho(u.s.size(), kRho * (1 - eps)), p(u.s.size(), 0.0);
  sph::physics::PressurePoisson ppe;
  const std::vector<double> no_divergence;
  sph::physics::PoissonInput in{u.s, u.pairs, rho, u.free, no_divergence, 1.0, kRho, {0, -9.8}, kDt, 1.2 * kDx};
  const auto st = ppe.solve(in, 1e-10, 5000, p);
  ASSERT_TRUE(st.converged);
  const double y0 = (ring - 0.5) * kDx, y1 = (ny - ring + 0.5) * kDx;  // continuum edges
  const double c = kRho * eps / (kDt * kDt) / 2.0;
  const int mid = nx / 2;
  const double peak_expected = c * (0.5 * (y0 + y1) - y0) * (0.5 * (y0 + y1) - y1);
  double peak = 0.0;
  for (int j = ring; j < ny - ring; ++j) {
    const int i = j * nx + mid;
    peak = std::min(peak, p[i]);
    const double y = u.s.x[i].y;
    const double expect = c * (y - y0) * (y - y1);
    EXPECT_NEAR(p[i], expect, 0.08 * std::abs(peak_expected)) << "row " << j;
  }
  EXPECT_NEAR(peak, peak_expected, 0.05 * std::abs(peak_expected));
}

TEST(PressurePoisson, DryWallRowsNextToTheMaterialCarryTheHydrostaticExtension) {
  // Water at rest (rho = rho0, no source) 20 x 10 on a floor of three wall rows, the top two
  // rows free: the solve gives the hydrostatic pressure and the wet first wall row its
  // continuation; the second row, too weakly tied to be an unknown, takes it after the solve
  // (not p = 0), one spacing of rho g below the first.
  const int nx = 20, ny = 10;
  std::vector<sph::Vec2> x = sph::test::square_lattice(nx, ny, kDx);
  const int nm = static_cast<int>(x.size());
  for (int k = 0; k < 3; ++k)
    for (int i = -3; i < nx + 3; ++i) x.push_back({(i + 0.5) * kDx, -(k + 0.5) * kDx});
  sph::ParticleSet s = sph::test::material_set(x, sph::Mode::Water, kRho * kDx * kDx, kRho);
  std::vector<char> free(x.size(), 0);
  for (int i = nm; i < s.size(); ++i) {
    s.pmat[i] = 0;
    s.layer[i] = (i - nm) / (nx + 6);
    s.normal[i] = {0.0, 1.0};
  }
  for (int i = 0; i < nm; ++i) free[i] = i / nx >= ny - 2;
  const kn::Kernel2 kernel = kn::BSpline<2>(1.2 * kDx);
  nb::NeighborRows rows;
  nb::cell_search(x, kn::support_of(kernel), rows);
  nb::PairList pl;
  nb::build_pairs(x, rows, kernel, pl);
  std::vector<double> rho(s.size(), kRho), p(s.size(), 0.0);
  sph::physics::PressurePoisson ppe;
  const std::vector<double> no_divergence;
  sph::physics::PoissonInput in{s, pl, rho, free, no_divergence, 1.0, kRho, {0, -9.8}, kDt, 1.2 * kDx};
  ASSERT_TRUE(ppe.solve(in, 1e-12, 5000, p).converged);
  const double rg = kRho * 9.8;
  for (int i = nm; i < s.size(); ++i) {
    const double xi = s.x[i].x;
    if (xi < 0.05 || xi > 0.15) continue;  // away from the floor's ends
    if (s.layer[i] == 0) {
      EXPECT_TRUE(ppe.wet()[i]) << i;
      EXPECT_GT(p[i], 0.0);
    }
    if (s.layer[i] == 1) {
      EXPECT_FALSE(ppe.wet()[i]) << i;
      const int above = i - (nx + 6);  // the first-row wall particle above it
      EXPECT_NEAR(p[i] - p[above], rg * kDx, 0.1 * rg * kDx) << i;
    }
  }
}

TEST(PressurePoisson, AFreeSurfacePressureLiftsTheWholeSolutionByItself) {
  // A jittered block with a source, its outer rows free. With the free-surface particles at
  // p_s (FSDEPTH: the hydrostatic pressure of their depth below the surface) instead of 0, the
  // Laplacian rows see only differences of p, so every unknown rises by p_s exactly, and the
  // free-surface particles hold p_s.
  Problem u = setup(14, 12, 2, 0.15);
  std::vector<double> rho(u.s.size(), kRho * (1 + 1e-3));
  const std::vector<double> no_divergence;
  const double ps = kRho * 9.8 * 0.5 * kDx;
  auto solve = [&](double surface) {
    std::vector<double> p(u.s.size(), 0.0);
    sph::physics::PressurePoisson ppe;
    sph::physics::PoissonInput in{u.s, u.pairs, rho, u.free, no_divergence, 1.0, kRho, {0, -9.8}, kDt, 1.2 * kDx};
    in.surface_pressure = surface;
    EXPECT_TRUE(ppe.solve(in, 1e-13, 5000, p).converged);
    return p;
  };
  const std::vector<double> p0 = solve(0.0), p1 = solve(ps);
  double scale = 0.0;
  for (double v : p0) scale = std::max(scale, std::abs(v));
  ASSERT_GT(scale, 10.0 * ps);   // the source's pressure dwarfs the lift
  for (int i = 0; i < u.s.size(); ++i) {
    if (u.free[i]) {
      EXPECT_EQ(p0[i], 0.0);
      EXPECT_EQ(p1[i], ps);
    } else {
      EXPECT_NEAR(p1[i] - p0[i], ps, 1e-8 * scale) << i;
    }
  }
}
