// The weakly compressible water as a list of terms: which terms a scene gets, in which order
// and stage, and that the list gives the rates of the physics functions it wraps, bit for bit.
#include "sph/terms/weakly_compressible_terms.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sph/geometry/discretize.h"
#include "sph/io/scene_file.h"
#include "sph/kernels/kernels.h"
#include "sph/model/initial_state.h"
#include "sph/neighbors/cell_search.h"
#include "sph/physics/artificial_viscosity_monaghan.h"
#include "sph/physics/continuity_rate.h"
#include "sph/physics/density_diffusion_molteni2009.h"
#include "sph/physics/pressure_gradient.h"
#include "sph/physics/viscosity_morris.h"
#include "sph/physics/wall_pressure_adami2012.h"

namespace {

struct Built {
  sph::Parameters p;
  sph::ParticleSet s;
};

// A water column in a tank, weakly compressible, with the given extra scene lines.
Built tank(const std::string& extra) {
  const std::string text =
      "mode water\nscheme weakly-compressible\ndensity 1000\nspacing 0.01\n"
      "steps 1\ndt 1e-4\ngravity 0 -9.81\n" + extra +
      "\nboundary tank layers 3\n 0 0.2\n 0 0\n 0.2 0\n 0.2 0.2\nend\n"
      "material 1 water\n 0 0\n 0.1 0\n 0.1 0.1\n 0 0.1\nend\n";
  sph::geometry::Discretization d = sph::geometry::discretize(sph::io::parse_scene("t", text));
  Built b{d.params, d.particles};
  sph::model::initial_state(b.s, b.p);
  return b;
}

std::vector<std::string> names(const sph::terms::TermListOf<2>& t) {
  std::vector<std::string> out;
  for (const auto& term : t) out.push_back(term->describe().substr(0, 12));
  return out;
}

}  // namespace

// The terms a scene gets follow its parameters; the terms that set a rate come first in their
// stage (continuity the density rate, the pressure force the acceleration).
TEST(WeaklyCompressibleTerms, TheListFollowsTheScene) {
  using sph::terms::Stage;
  Built all = tank("viscosity 1e-3\ndensity_diffusion 0.1\nartificial_viscosity 0.02");
  sph::terms::FluidOf<2> fluid;
  const auto t = sph::terms::weakly_compressible_terms<2>(all.p, fluid);
  EXPECT_EQ(names(t), (std::vector<std::string>{"continuity, ", "density diff", "Tait equatio",
                                                "walls: press", "pressure gra", "viscosity: N",
                                                "Monaghan art"}));
  const Stage stages[] = {Stage::DensityRate, Stage::DensityRate, Stage::State, Stage::State,
                          Stage::Force, Stage::Force, Stage::Force};
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_EQ(t[k]->stage(), stages[k]) << k;
  for (const auto& term : t) {
    EXPECT_FALSE(term->reads().empty());
    EXPECT_NE(sph::terms::term_line(*term).find(" -> "), std::string::npos);
  }
  Built bare = tank("density_diffusion 0\nartificial_viscosity 0\nviscosity 0");
  EXPECT_EQ(names(sph::terms::weakly_compressible_terms<2>(bare.p, fluid)),
            (std::vector<std::string>{"continuity, ", "Tait equatio", "walls: press",
                                      "pressure gra"}));
}

// Evaluated stage by stage, the list gives the density rate and the acceleration of the
// physics functions called in the same order, to the bit.
TEST(WeaklyCompressibleTerms, RatesAreThoseOfThePhysicsFunctions) {
  Built b = tank("viscosity 1e-3\ndensity_diffusion 0.1\nartificial_viscosity 0.02");
  sph::ParticleSet& s = b.s;
  const int n = s.size();
  for (int i = 0; i < n; ++i)
    if (!s.is_boundary(i)) {
      s.v[i] = {0.1 * std::sin(37.0 * i), -0.05 * std::cos(11.0 * i)};
      s.rho[i] *= 1.0 + 1e-3 * std::sin(5.0 * i);
    }
  sph::kernels::Kernel2 kernel;
  ASSERT_TRUE(sph::kernels::make_kernel(b.p.kernel, b.p.smoothing_length, kernel));
  sph::neighbors::NeighborRows rows;
  sph::neighbors::cell_search(s.x, sph::kernels::support_of(kernel), rows);
  sph::neighbors::PairList pairs;
  sph::neighbors::build_pairs(s.x, rows, kernel, pairs);
  std::vector<char> active(n);
  for (int i = 0; i < n; ++i) active[i] = !s.is_boundary(i);

  sph::terms::FluidOf<2> fluid;
  fluid.eos = {1000.0, 20.0, 7.0};
  fluid.viscosity = b.p.viscosity;
  fluid.h = b.p.smoothing_length;
  fluid.dx = b.p.spacing;
  fluid.g = {0.0, -9.81};
  const auto terms = sph::terms::weakly_compressible_terms<2>(b.p, fluid);
  sph::ParticleSet a = s;
  std::vector<double> drho;
  std::vector<sph::Vec2> acc(n);
  const std::vector<double> c0(n, 20.0);
  sph::terms::RatesOf<2> r{a, pairs, active, a.rho, a.v, c0, drho, acc, nullptr};
  sph::terms::apply_stage(terms, sph::terms::Stage::DensityRate, r);
  sph::terms::apply_stage(terms, sph::terms::Stage::State, r);
  sph::terms::apply_stage(terms, sph::terms::Stage::Force, r);

  sph::ParticleSet e = s;
  std::vector<double> drho_e;
  sph::physics::continuity_rate(pairs, e.m, e.v, drho_e);
  const sph::physics::DensityDiffusionOf<2> dd{0.1, fluid.h, 20.0, 1000.0, fluid.g};
  sph::physics::add_density_diffusion(dd, e, pairs, e.rho, drho_e);
  for (int i = 0; i < n; ++i)
    if (!e.is_boundary(i)) e.p[i] = sph::physics::tait_pressure(fluid.eos, e.rho[i]);
  sph::physics::wall_pressure(e, pairs, fluid.eos, fluid.g, e.p, e.rho);
  std::vector<sph::Vec2> acc_e(n);
  sph::physics::pressure_acceleration(e, pairs, e.rho, e.p, acc_e, nullptr);
  const std::vector<double> mu(n, fluid.viscosity);
  const sph::physics::ViscosityInputOf<2> vin{e, pairs, e.rho, mu, fluid.h, fluid.dx,
                                              b.p.noslip_beta_max};
  sph::physics::add_viscous_acceleration(vin, acc_e, nullptr);
  const std::vector<double> c(n, 20.0);
  sph::physics::add_monaghan_viscosity(sph::physics::MonaghanViscosity{0.02, 0.0, 0.01, fluid.h},
                                       pairs, e.m, e.rho, e.v, c, active, acc_e);
  ASSERT_EQ(drho.size(), drho_e.size());
  int moving = 0;
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(drho[i], drho_e[i]) << i;
    EXPECT_EQ(a.p[i], e.p[i]) << i;
    EXPECT_EQ(a.rho[i], e.rho[i]) << i;
    EXPECT_EQ(acc[i].x, acc_e[i].x) << i;
    EXPECT_EQ(acc[i].y, acc_e[i].y) << i;
    moving += !s.is_boundary(i) && sph::norm(acc[i]) > 0;
  }
  EXPECT_GT(moving, 50);
}
