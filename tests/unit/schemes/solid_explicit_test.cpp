// The explicit solid scheme (EP = 1, 2, 3): what a scene allocates and runs, stability over
// the stiffness range, and the returns of the plastic laws inside the SPH loop.
#include "sph/schemes/solid_explicit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sph/analysis/ep_measures.h"
#include "sph/core/error.h"
#include "sph/geometry/discretize.h"
#include "sph/geometry/velocity_profile.h"
#include "sph/io/scene_file.h"
#include "sph/model/build_scheme.h"
#include "sph/model/initial_state.h"
#include "sph/physics/drucker_prager.h"
#include "sph/physics/modified_cam_clay.h"

namespace {

struct Built {
  sph::Parameters p;
  sph::ParticleSet s;
};

// A block of material on a fixed floor, from a scene text.
Built block(const std::string& mode, const std::string& extra, double gy = -9.81) {
  const std::string text = "mode " + mode + "\ndensity 2000\nspacing 0.01\nsteps 1\ndt 1e-4\n" +
                           "gravity 0 " + std::to_string(gy) + "\n" + extra +
                           "\nboundary floor layers 3 fixed xy\n -0.1 0\n 0.2 0\nend\n"
                           "material 1 block\n 0 0\n 0.1 0\n 0.1 0.1\n 0 0.1\nend\n";
  sph::geometry::Discretization d = sph::geometry::discretize(sph::io::parse_scene("t", text));
  Built b{d.params, d.particles};
  sph::model::initial_state(b.s, b.p);
  return b;
}

// Advances `steps` steps, each at the scheme's stable step; returns the largest speed.
double run(Built& b, int steps, sph::schemes::Scheme& scheme) {
  scheme.prepare(b.s, 0.0);
  double vmax = 0.0;
  for (int k = 0; k < steps; ++k) {
    const sph::schemes::StepBound bound = scheme.stable_step(b.s);
    EXPECT_TRUE(std::isfinite(bound.dt) && bound.dt > 0);
    sph::schemes::StepReport rep;
    scheme.advance(b.s, bound.dt, k + 1, 0.0, rep);
    for (int i = 0; i < b.s.size(); ++i) {
      EXPECT_TRUE(sph::finite(b.s.x[i]) && sph::finite(b.s.v[i])) << "particle " << i;
      EXPECT_TRUE(std::isfinite(b.s.stress.sxx[i]) && std::isfinite(b.s.stress.sxy[i]));
      if (!b.s.is_boundary(i)) vmax = std::max(vmax, sph::norm(b.s.v[i]));
    }
    if (::testing::Test::HasFailure()) break;
  }
  return vmax;
}

}  // namespace

TEST(SolidExplicit, SolidSceneHasNoPressureAndWaterSceneNoStress) {
  Built solid = block("elastic", "young 1e6\npoisson 0.3");
  EXPECT_TRUE(solid.s.has_stress());
  EXPECT_FALSE(solid.s.has_pressure());
  EXPECT_TRUE(solid.s.p.empty());
  auto scheme = sph::model::build_scheme(solid.p);
  EXPECT_NE(dynamic_cast<sph::schemes::SolidExplicit*>(scheme.get()), nullptr);
  for (const std::string& t : scheme->terms()) EXPECT_EQ(t.find("Poisson"), std::string::npos) << t;
  sph::schemes::StepReport rep;
  scheme->prepare(solid.s, 0.0);
  scheme->advance(solid.s, 1e-5, 1, 0.0, rep);
  EXPECT_EQ(rep.solver_iterations, 0);   // no pressure solve ran
  EXPECT_TRUE(solid.s.p.empty());

  Built water = block("water", "");
  EXPECT_FALSE(water.s.has_stress());
  EXPECT_TRUE(water.s.stress.sxx.empty());
  EXPECT_TRUE(water.s.stress.pc.empty());
  auto ws = sph::model::build_scheme(water.p);
  EXPECT_EQ(dynamic_cast<sph::schemes::SolidExplicit*>(ws.get()), nullptr);
  // The solid scheme refuses a set without stress fields.
  EXPECT_THROW(sph::schemes::SolidExplicit(solid.p, sph::kernels::BSpline<2>(0.012)).prepare(water.s, 0.0),
               std::logic_error);
}

TEST(SolidExplicit, StableFromOneKilopascalToTenGigapascal) {
  for (double E : {1e3, 1e5, 1e7, 1e9, 1e10}) {
    Built b = block("elastic", "young " + std::to_string(E) + "\npoisson 0.3");
    auto scheme = sph::model::build_scheme(b.p);
    auto* solid = dynamic_cast<sph::schemes::SolidExplicit*>(scheme.get());
    ASSERT_NE(solid, nullptr);
    scheme->prepare(b.s, 0.0);
    const double c = std::sqrt(E * 0.7 / (1.3 * 0.4) / 2000.0);   // (K + 4G/3) / rho, nu 0.3
    EXPECT_NEAR(solid->wave_speed(), c, 1e-9 * c);
    // The step respects 0.4 h / c (eq. 2.108).
    EXPECT_LE(scheme->stable_step(b.s).dt, 0.4 * b.p.smoothing_length / c * (1 + 1e-12));
    const double vmax = run(b, 300, *scheme);
    // Settling under gravity for 300 stable steps: no runaway (free fall over that time
    // would give g t; an unstable scheme grows without bound).
    const double t = 300 * 0.4 * b.p.smoothing_length / c;
    EXPECT_LT(vmax, 9.81 * t + 0.05 * c) << "E = " << E;
  }
}

TEST(SolidExplicit, NearlyIncompressibleStable) {
  Built b = block("elastic", "young 1e6\npoisson 0.49");
  auto scheme = sph::model::build_scheme(b.p);
  const double vmax = run(b, 500, *scheme);
  EXPECT_LT(vmax, 0.5);
}

TEST(SolidExplicit, StressOutsideTheYieldSurfaceIsReturned) {
  Built b = block("drucker-prager", "young 1e7\npoisson 0.3\nfriction_angle 30\ncohesion 1000");
  // A start far outside the cone: pure shear of 1 MPa with no confinement.
  for (int i = 0; i < b.s.size(); ++i) {
    b.s.stress.sxy[i] = 1e6;
    b.s.stress.sxx[i] = b.s.stress.syy[i] = b.s.stress.szz[i] = -1e3;
  }
  auto scheme = sph::model::build_scheme(b.p);
  run(b, 5, *scheme);
  const sph::physics::DruckerPrager dp =
      sph::physics::make_drucker_prager(1e7, 0.3, 30, 1000, 0, 0);
  for (int i = 0; i < b.s.size(); ++i) {
    if (b.s.is_boundary(i)) continue;
    const sph::physics::Stress2 st{b.s.stress.sxx[i], b.s.stress.syy[i], b.s.stress.szz[i],
                                   b.s.stress.sxy[i]};
    EXPECT_LE(sph::physics::dp_yield(dp, st), 1e-6 * sph::physics::dp_yield_scale(dp, st));
    EXPECT_GT(b.s.stress.plastic_strain[i], 0.0);
  }
}

TEST(SolidExplicit, FrictionAnglesZeroAndSixty) {
  for (double phi : {0.0, 60.0}) {
    Built b = block("drucker-prager", "young 1e6\npoisson 0.3\nfriction_angle " +
                                          std::to_string(phi) + "\ncohesion " +
                                          (phi == 0 ? "500" : "0") + "\nk0 0.5\ncontinuity 3");
    auto scheme = sph::model::build_scheme(b.p);
    const double vmax = run(b, 400, *scheme);
    EXPECT_LT(vmax, 2.0) << "phi = " << phi;
  }
}

TEST(SolidExplicit, CamClayHasNoNaNAtVanishingPressure) {
  // A Cam-Clay block starting at p0 = 1 Pa under gravity: p' -> 0 at the surface.
  Built b = block("cam-clay", "poisson 0.3\nlambda 0.2\nkappa 0.05\ne0 1\nM 1.2\np0 1\nocr 1");
  auto scheme = sph::model::build_scheme(b.p);
  run(b, 200, *scheme);
  for (int i = 0; i < b.s.size(); ++i) {
    EXPECT_TRUE(std::isfinite(b.s.stress.pc[i]));
    EXPECT_GT(b.s.stress.pc[i], 0.0);
  }
}

TEST(SolidExplicit, OverconsolidatedCamClayReachesItsUndrainedStrength) {
  // OCR 4 at one material point under the SPH scheme's Jaumann step: the undrained path ends
  // on the critical state p_f = p0 (pc0 / (2 p0))^Lambda = p0 2^Lambda, q_f = M p_f.
  sph::Parameters p;
  p.mode = sph::Mode::CamClay;
  p.mcc_lambda = 0.355;
  p.mcc_kappa = 0.0577;
  p.mcc_e0 = 1.55;
  p.mcc_M = 1.55;
  p.mcc_p0 = 1e5;
  p.mcc_ocr = 4.0;
  p.poisson = 0.33;
  const auto path = sph::analysis::simple_shear_cam_clay(p, 1.5, 3000);
  const double Lambda = (p.mcc_lambda - p.mcc_kappa) / p.mcc_lambda;
  const double pf = p.mcc_p0 * std::pow(2.0, Lambda);
  EXPECT_NEAR(path.p.back(), pf, 0.005 * pf);
  EXPECT_NEAR(path.q.back(), p.mcc_M * pf, 0.005 * p.mcc_M * pf);
  EXPECT_GT(pf, p.mcc_p0);   // an overconsolidated sample dilates its way up (p' rises)
}

TEST(VelocityProfile, CantileverFirstMode) {
  using sph::geometry::cantilever_mode1_velocity;
  EXPECT_DOUBLE_EQ(cantilever_mode1_velocity(0.0, 0.2, 0.05, 44.72), 0.0);
  EXPECT_DOUBLE_EQ(cantilever_mode1_velocity(-0.01, 0.2, 0.05, 44.72), 0.0);
  EXPECT_NEAR(cantilever_mode1_velocity(0.2, 0.2, 0.05, 44.72), 0.05 * 44.72, 1e-3);
  // Monotone from the clamp to the tip.
  double last = 0.0;
  for (int k = 1; k <= 20; ++k) {
    const double v = cantilever_mode1_velocity(0.01 * k, 0.2, 0.05, 44.72);
    EXPECT_GT(v, last);
    last = v;
  }
}

TEST(VelocityProfile, BarFirstAxialMode) {
  using sph::geometry::bar_mode1_velocity;
  EXPECT_DOUBLE_EQ(bar_mode1_velocity(0.0, 0.2, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(bar_mode1_velocity(-0.01, 0.2, 0.5), 0.0);
  EXPECT_NEAR(bar_mode1_velocity(0.2, 0.2, 0.5), 0.5, 1e-12);
  EXPECT_NEAR(bar_mode1_velocity(0.1, 0.2, 0.5), 0.5 * std::sqrt(0.5), 1e-12);
  EXPECT_DOUBLE_EQ(bar_mode1_velocity(0.25, 0.2, 0.5), 0.5);   // past the free end
  // The mode of u_tt = c^2 u_xx with u(0) = 0, u_x(L) = 0: v'' = -(pi / 2L)^2 v.
  const double x = 0.07, e = 1e-4, k = 0.5 * 3.14159265358979323846 / 0.2;
  const double d2 = (bar_mode1_velocity(x + e, 0.2, 0.5) - 2 * bar_mode1_velocity(x, 0.2, 0.5) +
                     bar_mode1_velocity(x - e, 0.2, 0.5)) / (e * e);
  EXPECT_NEAR(d2, -k * k * bar_mode1_velocity(x, 0.2, 0.5), 1e-4 * k * k);
}

TEST(VelocityProfile, SceneKeywordSetsParticleVelocities) {
  const std::string text =
      "mode elastic\ndensity 1000\nyoung 2e6\npoisson 0.3\nspacing 0.01\nsteps 1\ndt 1e-5\n"
      "material 1 plate velocity_profile cantilever 0 0.2 0.05 44.72\n 0 0\n 0.2 0\n 0.2 0.02\n"
      " 0 0.02\nend\n";
  const auto d = sph::geometry::discretize(sph::io::parse_scene("t", text));
  for (int i = 0; i < d.particles.size(); ++i) {
    EXPECT_DOUBLE_EQ(d.particles.v[i].x, 0.0);
    EXPECT_DOUBLE_EQ(d.particles.v[i].y,
                     sph::geometry::cantilever_mode1_velocity(d.particles.x[i].x, 0.2, 0.05, 44.72));
  }
  EXPECT_THROW(sph::io::parse_scene("t", "mode elastic\ndensity 1\nyoung 1\npoisson 0.3\n"
                                         "spacing 0.01\nsteps 1\ndt 1\nmaterial 1 velocity_profile "
                                         "wobble 1 2 3 4\n 0 0\n 1 0\n 1 1\nend\n"),
               sph::InputError);
  // The axial mode: three numbers, along x.
  const auto a = sph::geometry::discretize(sph::io::parse_scene(
      "t", "mode elastic\ndensity 1000\nyoung 2e6\npoisson 0.3\nspacing 0.01\nsteps 1\n"
           "dt 1e-5\nmaterial 1 bar velocity_profile axial 0 0.2 0.4\n 0 0\n 0.2 0\n 0.2 0.02\n"
           " 0 0.02\nend\n"));
  for (int i = 0; i < a.particles.size(); ++i) {
    EXPECT_DOUBLE_EQ(a.particles.v[i].y, 0.0);
    EXPECT_DOUBLE_EQ(a.particles.v[i].x,
                     sph::geometry::bar_mode1_velocity(a.particles.x[i].x, 0.2, 0.4));
  }
  // Too few numbers for the axial mode: refused, the message naming both forms.
  try {
    sph::io::parse_scene("t", "mode elastic\ndensity 1\nyoung 1\npoisson 0.3\nspacing 0.01\n"
                              "steps 1\ndt 1\nmaterial 1 velocity_profile axial 0 0.2\n 0 0\n 1 0\n"
                              " 1 1\nend\n");
    ADD_FAILURE() << "an axial profile without its speed was accepted";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("velocity_profile axial X0 L V0"), std::string::npos) << e.what();
  }
}
