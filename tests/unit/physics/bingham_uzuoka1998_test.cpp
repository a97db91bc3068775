// Bingham equivalent viscosity (eqs. 4.6-4.10) against hand values, the shear-rate invariant on
// linear velocity fields, and the gamma_dot -> 0 guard.
#include "sph/physics/bingham_uzuoka1998.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.h"
#include "sph/neighbors/cell_search.h"

namespace ph = sph::physics;

namespace {
ph::BinghamMaterial material(double c, double phi_deg, double eta0 = 1.0, double eta_max = 1e8) {
  sph::Parameters p;
  p.mode = sph::Mode::Bingham;
  p.viscosity = eta0;
  p.cohesion = c;
  p.friction_angle = phi_deg;
  p.eta_max = eta_max;
  return ph::bingham_material(p);
}
}  // namespace

TEST(Bingham, YieldStressHandValues) {
  // tau_y = sigma_n tan(phi) + c: 1e4 Pa at 30 deg -> 5773.50 Pa; 45 deg -> 1e4 + c.
  EXPECT_NEAR(ph::bingham_yield_stress(material(0, 30), 1e4), 5773.5027, 1e-3);
  EXPECT_NEAR(ph::bingham_yield_stress(material(300, 45), 1e4), 10300.0, 1e-8);
  // Tension (negative pressure) keeps only the cohesion.
  EXPECT_DOUBLE_EQ(ph::bingham_yield_stress(material(500, 30), -2e3), 500.0);
}

TEST(Bingham, EquivalentViscosityAndCap) {
  const auto m = material(800, 0);
  // eta' = 1 + 800 / 2 = 401 Pa s.
  EXPECT_DOUBLE_EQ(ph::bingham_equivalent_viscosity(m, 800, 2.0), 401.0);
  // Below gamma = tau_y / (eta_max - eta0) = 8e-6 1/s the cap holds.
  EXPECT_DOUBLE_EQ(ph::bingham_equivalent_viscosity(m, 800, 1e-6), 1e8);
  EXPECT_DOUBLE_EQ(ph::bingham_equivalent_viscosity(m, 800, 0.0), 1e8);
  // No yield stress: Newtonian eta0 at any rate, also at zero rate.
  EXPECT_DOUBLE_EQ(ph::bingham_equivalent_viscosity(m, 0.0, 3.0), 1.0);
  // tau = eta' gamma = eta0 gamma + tau_y (eq. 4.5) above yield.
  const double g = 0.37;
  EXPECT_NEAR(ph::bingham_equivalent_viscosity(m, 800, g) * g, 1.0 * g + 800, 1e-9);
}

namespace {
// Shear rate of a linear field u = G x on an 20 x 20 lattice, at the centre particle.
double centre_rate(double gxx, double gxy, double gyx, double gyy) {
  const double dx = 0.01, rho = 1000;
  auto s = sph::test::material_set(sph::test::square_lattice(20, 20, dx), sph::Mode::Bingham,
                                   rho * dx * dx, rho);
  for (int i = 0; i < s.size(); ++i)
    s.v[i] = {gxx * s.x[i].x + gxy * s.x[i].y, gyx * s.x[i].x + gyy * s.x[i].y};
  const auto kernel = sph::kernels::BSpline<2>(1.2 * dx);
  sph::neighbors::NeighborRows rows;
  sph::neighbors::cell_search(s.x, sph::kernels::support_of(kernel), rows);
  sph::neighbors::PairList pl;
  sph::neighbors::build_pairs(s.x, rows, kernel, pl);
  std::vector<double> gamma;
  ph::shear_rate(s, pl, s.rho, dx, 1.5, gamma);
  return gamma[10 * 20 + 10];
}
}  // namespace

TEST(Bingham, ShearRateInvariant) {
  // Simple shear u = (g y, 0): gamma_dot = g.
  EXPECT_NEAR(centre_rate(0, 2.0, 0, 0), 2.0, 0.02);
  // Pure shear u = (e x, -e y): gamma_dot = 2 e.
  EXPECT_NEAR(centre_rate(1.5, 0, 0, -1.5), 3.0, 0.03);
  // Rigid rotation and uniform expansion do not shear.
  EXPECT_NEAR(centre_rate(0, 1.0, -1.0, 0), 0.0, 1e-9);
  EXPECT_NEAR(centre_rate(1.0, 0, 0, 1.0), 0.0, 1e-9);
}

namespace {
// A 10 x 10 lattice at rest, 1 cm, with its pairs (h = 1.2 dx), and the parameters of a law.
struct Block {
  sph::ParticleSet s;
  sph::neighbors::PairList pl;
};
Block block_at_rest(double rho) {
  const double dx = 0.01;
  Block b{sph::test::material_set(sph::test::square_lattice(10, 10, dx), sph::Mode::Bingham,
                                  rho * dx * dx, rho),
          {}};
  const auto kernel = sph::kernels::BSpline<2>(1.2 * dx);
  sph::neighbors::NeighborRows rows;
  sph::neighbors::cell_search(b.s.x, sph::kernels::support_of(kernel), rows);
  sph::neighbors::build_pairs(b.s.x, rows, kernel, b.pl);
  return b;
}
sph::Parameters law_parameters(double eta0, double c, double phi_deg, double eta_max) {
  sph::Parameters p;
  p.mode = sph::Mode::Bingham;
  p.spacing = 0.01;
  p.viscosity = eta0;
  p.cohesion = c;
  p.friction_angle = phi_deg;
  p.eta_max = eta_max;
  return p;
}
}  // namespace

TEST(Bingham, LawAtRestGivesTheCapEverywhere) {
  // A zero-strain-rate start: every material particle gets eta_max, no NaN.
  Block b = block_at_rest(2000);
  std::vector<double> mu;
  const double top = ph::bingham_viscosity(law_parameters(1.0, 100, 0, 1e10))(b.s, b.pl, b.s.rho, mu);
  EXPECT_DOUBLE_EQ(top, 1e10);
  for (double m : mu) EXPECT_DOUBLE_EQ(m, 1e10);
}

TEST(Bingham, NoYieldStressIsNewtonianAtRestToo) {
  // c = 0 and phi = 0: eta0 everywhere, at rest and sheared, whatever the cap.
  Block b = block_at_rest(1800);
  std::vector<double> mu;
  const auto law = ph::bingham_viscosity(law_parameters(2100, 0, 0, 1e10));
  EXPECT_DOUBLE_EQ(law(b.s, b.pl, b.s.rho, mu), 2100);
  for (double m : mu) EXPECT_DOUBLE_EQ(m, 2100);
  for (int i = 0; i < b.s.size(); ++i) b.s.v[i] = {3.0 * b.s.x[i].y, 0.0};
  EXPECT_DOUBLE_EQ(law(b.s, b.pl, b.s.rho, mu), 2100);
  for (double m : mu) EXPECT_DOUBLE_EQ(m, 2100);
  // With a cohesion the same shear gives more than eta0.
  EXPECT_GT(ph::bingham_viscosity(law_parameters(2100, 50, 0, 1e10))(b.s, b.pl, b.s.rho, mu), 2100);
}
