// The projection scheme as a list of terms: which terms a scene gets and in which order, that
// each acts in its own stage and leaves the others alone, and that the projection of a tank at
// rest gives its hydrostatic pressure.
#include "sph/terms/projection_terms.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sph/geometry/discretize.h"
#include "sph/io/scene_file.h"
#include "sph/kernels/kernels.h"
#include "sph/model/initial_state.h"
#include "sph/neighbors/cell_search.h"
#include "sph/physics/bingham_uzuoka1998.h"
#include "sph/physics/density_summation.h"
#include "sph/schemes/projection_isph.h"

namespace {

using sph::terms::ProjectionStage;

struct Built {
  sph::Parameters p;
  sph::ParticleSet s;
};

// The particles and parameters of a scene, in their initial state (fc).
Built built(const std::string& scene) {
  sph::geometry::Discretization d = sph::geometry::discretize(sph::io::parse_scene("t", scene));
  Built b{d.params, d.particles};
  sph::model::initial_state(b.s, b.p);
  return b;
}

// A water column 0.1 m deep in a tank, with the given extra scene lines.
Built tank(const std::string& extra) {
  return built("mode water\ndensity 1000\nviscosity 1e-3\nspacing 0.01\nsteps 1\ndt 1e-3\n"
               "gravity 0 -9.81\n" + extra +
               "\nboundary tank layers 3\n 0 0.2\n 0 0\n 0.2 0\n 0.2 0.2\nend\n"
               "material 1 water\n 0 0\n 0.2 0\n 0.2 0.1\n 0 0.1\nend\n");
}

sph::terms::ProjectionTermListOf<2> list(const Built& b, const sph::kernels::Kernel2& kernel) {
  return sph::terms::projection_terms<2>(b.p, kernel,
                                         sph::schemes::newtonian_viscosity<2>(b.p.viscosity),
                                         "Newtonian");
}

std::vector<std::string> names(const sph::terms::ProjectionTermListOf<2>& t) {
  std::vector<std::string> out;
  for (const auto& term : t) out.push_back(term->describe().substr(0, 12));
  return out;
}

sph::kernels::Kernel2 kernel_of(const sph::Parameters& p) {
  sph::kernels::Kernel2 k;
  EXPECT_TRUE(sph::kernels::make_kernel(p.kernel, p.smoothing_length, k));
  return k;
}

}  // namespace

TEST(ProjectionTerms, TheListFollowsTheScene) {
  // 2D water flags its free surface by density, by the position divergence and where a
  // particle is alone at a wall, unless the scene sets free_surface_divr 0 and
  // free_surface_alone 0 (the book's density criterion alone).
  Built bare = tank("free_surface_divr 0\nfree_surface_alone 0");
  const auto k = kernel_of(bare.p);
  EXPECT_EQ(names(list(bare, k)), (std::vector<std::string>{"viscosity: N", "free surface",
                                                            "pressure Poi", "wall guard: "}));
  // One term takes both divergence criteria, in one pass; either alone keeps it.
  Built plain = tank("");
  EXPECT_EQ(plain.p.free_surface_divr, sph::kDefaultFreeSurfaceDivr2);
  EXPECT_EQ(plain.p.free_surface_alone, sph::kDefaultFreeSurfaceAlone2);
  const auto pt = list(plain, k);
  EXPECT_EQ(names(pt), (std::vector<std::string>{"viscosity: N", "free surface", "free surface",
                                                 "pressure Poi", "wall guard: "}));
  EXPECT_NE(pt[2]->describe().find("div r < 1.5"), std::string::npos) << pt[2]->describe();
  EXPECT_NE(pt[2]->describe().find("alone at a wall"), std::string::npos) << pt[2]->describe();
  for (const char* one : {"free_surface_divr 0", "free_surface_alone 0"}) {
    Built b = tank(one);
    EXPECT_EQ(names(list(b, k)),
              (std::vector<std::string>{"viscosity: N", "free surface", "free surface",
                                        "pressure Poi", "wall guard: "}))
        << one;
  }
  Built all = tank("xsph 0.5\nshifting 0.5\nfree_surface_divr 1.5");
  const auto t = list(all, k);
  EXPECT_EQ(names(t), (std::vector<std::string>{"viscosity: N", "free surface", "free surface",
                                                "pressure Poi", "XSPH chi = 0", "particle shi",
                                                "wall guard: "}));
  for (const auto& term : t) {
    EXPECT_FALSE(term->reads().empty());
    EXPECT_NE(sph::terms::term_line(*term).find(" -> "), std::string::npos);
  }
}

// Each term acts in its stages only: run every other stage and nothing a term writes moves.
TEST(ProjectionTerms, EachTermActsInItsOwnStagesOnly) {
  Built b = tank("xsph 0.5\nshifting 0.5\nfree_surface_divr 1.5");
  sph::ParticleSet& s = b.s;
  const int n = s.size();
  for (int i = 0; i < n; ++i)
    if (!s.is_boundary(i)) s.v[i] = {0.1 * std::sin(37.0 * i), -0.05 * std::cos(11.0 * i)};
  const auto kernel = kernel_of(b.p);
  sph::neighbors::NeighborRows rows;
  sph::neighbors::cell_search(s.x, sph::kernels::support_of(kernel), rows);
  sph::neighbors::PairList pairs;
  sph::neighbors::build_pairs(s.x, rows, kernel, pairs);
  std::vector<double> rho;
  sph::physics::density_summation(pairs, s.m, rho);
  for (int i = 0; i < n; ++i)
    if (s.is_boundary(i)) rho[i] = b.p.density;
  const auto terms = list(b, kernel);
  // The stages each term acts in (the viscosity's Correction only when implicit: not here).
  const std::vector<std::vector<ProjectionStage>> own = {
      {ProjectionStage::Predictor},   {ProjectionStage::FreeSurface},
      {ProjectionStage::FreeSurface}, {ProjectionStage::Pressure},
      {ProjectionStage::Motion},      {ProjectionStage::Placement},
      {ProjectionStage::Placement}};
  ASSERT_EQ(terms.size(), own.size());
  const ProjectionStage all[] = {ProjectionStage::Predictor, ProjectionStage::FreeSurface,
                                 ProjectionStage::Pressure,  ProjectionStage::Correction,
                                 ProjectionStage::Motion,    ProjectionStage::Placement};
  for (std::size_t k = 0; k < terms.size(); ++k) {
    sph::ParticleSet a = s;
    std::vector<sph::Vec2> ustar(n, sph::Vec2{0.5, 0.5}), vnew(n, sph::Vec2{0.25, 0.25});
    sph::schemes::StepReport report;
    sph::terms::ProjectionStepOf<2> st{a,     pairs, rho,       ustar, vnew, &vnew, nullptr,
                                       {0.0, -9.81}, 1e-3, 0, 0.0, report};
    for (ProjectionStage stage : all) {
      bool mine = false;
      for (ProjectionStage o : own[k]) mine = mine || o == stage;
      if (mine) continue;
      terms[k]->apply(stage, st);
    }
    EXPECT_EQ(st.vmove, &vnew) << terms[k]->describe();
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(a.x[i].x, s.x[i].x) << terms[k]->describe();
      ASSERT_EQ(a.x[i].y, s.x[i].y) << terms[k]->describe();
      ASSERT_EQ(a.v[i].x, s.v[i].x) << terms[k]->describe();
      ASSERT_EQ(a.p[i], s.p[i]) << terms[k]->describe();
      ASSERT_EQ(a.free_surface[i], s.free_surface[i]) << terms[k]->describe();
      ASSERT_EQ(ustar[i].x, 0.5) << terms[k]->describe();
      ASSERT_EQ(vnew[i].x, 0.25) << terms[k]->describe();
    }
  }
}

// A tank at rest: one step of the scheme built from the list gives the hydrostatic pressure at
// the floor (rho g H, H = 0.1 m) within 5 %, and leaves the water at rest to 1 % of sqrt(g H).
TEST(ProjectionTerms, OneStepOfATankAtRestIsHydrostatic) {
  Built b = tank("");
  const auto kernel = kernel_of(b.p);
  sph::schemes::ProjectionISPHOf<2> scheme(b.p, kernel,
                                            sph::schemes::newtonian_viscosity<2>(b.p.viscosity),
                                            "Newtonian");
  sph::ParticleSet& s = b.s;
  scheme.prepare(s, 0.0);
  sph::schemes::StepReport report;
  scheme.advance(s, b.p.dt, 1, 0.0, report);
  EXPECT_GT(report.solver_iterations, 0);
  EXPECT_GT(report.free_surface, 10);
  double p_floor = 0.0;
  int count = 0;
  double vmax = 0.0;
  for (int i = 0; i < s.size(); ++i) {
    if (s.is_boundary(i)) continue;
    vmax = std::max(vmax, sph::norm(s.v[i]));
    if (s.x[i].y < 0.01 && s.x[i].x > 0.05 && s.x[i].x < 0.15) p_floor += s.p[i], ++count;
  }
  ASSERT_GT(count, 0);
  // The first row sits half a spacing above the floor: rho g (H - dx / 2).
  EXPECT_NEAR(p_floor / count, 1000.0 * 9.81 * 0.095, 0.05 * 1000.0 * 9.81 * 0.095);
  EXPECT_LT(vmax, 0.01 * std::sqrt(9.81 * 0.1));
}

// A cohesionless heap below its friction angle (slopes 20 deg, phi 30 deg, 2 cm): with the
// implicit viscous step after the projection (VSPLIT after) the yield stress resists the
// step's net force, g and the pressure gradient together, and the heap comes to rest; with the
// Strang split V P V the second half adds half a step of g that no pressure balances, its
// strain rate keeps the viscosity off its cap, and the heap creeps (docs/physics-bingham.md).
TEST(ProjectionTerms, AHeapBelowItsFrictionAngleRestsWithTheViscousStepAfterTheProjection) {
  auto creep = [](const std::string& split) {
    Built b = built(
        "mode bingham\ndensity 2000\nviscosity 1\ncohesion 0\nfriction_angle 30\n"
        "eta_max 1e8\nspacing 0.02\nsmoothing_length 0.02\nsteps 1\ndt 0.005\n"
        "gravity 0 -9.81\nviscous_split " + split +
        "\nboundary bed layers 3\n -0.8 0.2\n -0.8 0\n 0.8 0\n 0.8 0.2\nend\n"
        "material 1 soil\n -0.5 0\n 0.5 0\n 0 0.182\nend\n");
    const auto kernel = kernel_of(b.p);
    sph::schemes::ProjectionISPHOf<2> scheme(b.p, kernel, sph::physics::bingham_viscosity<2>(b.p),
                                            "Bingham");
    scheme.prepare(b.s, 0.0);
    // 1 s to settle, then the mean displacement over the next 0.5 s.
    std::vector<sph::Vec2> x1;
    for (long step = 1; step <= 300; ++step) {
      if (step == 201) x1 = b.s.x;
      sph::schemes::StepReport report;
      scheme.advance(b.s, b.p.dt, step, (step - 1) * b.p.dt, report);
    }
    // The mean over the heap: a toe particle may still slide (the lattice's corner).
    double moved = 0.0;
    int n = 0;
    for (int i = 0; i < b.s.size(); ++i)
      if (!b.s.is_boundary(i)) moved += sph::norm(b.s.x[i] - x1[i]), ++n;
    return moved / n / b.p.spacing;
  };
  const double after = creep("after"), strang = creep("strang");
  std::printf("mean displacement from 1 s to 1.5 s / dx: after %.3g, strang %.3g\n", after,
              strang);
  EXPECT_LT(after, 0.05);   // measured 0.0044 dx
  EXPECT_GT(strang, 0.1);   // measured 0.39 dx
}
