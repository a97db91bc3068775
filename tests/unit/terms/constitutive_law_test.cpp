// The constitutive laws as units: each updates a whole phase as its pointwise law updates each
// particle (to the bit), leaves the skipped particles alone, and gives the wave speed of its
// stiffness.
#include "sph/terms/constitutive_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sph/physics/drucker_prager.h"
#include "sph/physics/linear_elastic.h"
#include "sph/physics/modified_cam_clay.h"

namespace {

sph::Parameters material(sph::Mode mode) {
  sph::Parameters p;
  p.mode = mode;
  p.density = 2000.0;
  p.young = 5e6;
  p.poisson = 0.3;
  p.friction_angle = 30.0;
  p.cohesion = 1e3;
  p.dilatancy_angle = 0.0;
  p.tension_cutoff = 0.0;
  p.mcc_lambda = 0.2;
  p.mcc_kappa = 0.04;
  p.mcc_M = 1.2;
  p.mcc_e0 = 1.0;
  p.mcc_p0 = 1e5;
  return p;
}

// n particles under compression with random strain rates and spins.
sph::ParticleSet phase(sph::Mode mode, int n) {
  sph::ParticleSet s;
  s.resize_geometry(n);
  s.allocate_state(mode);
  for (int i = 0; i < n; ++i) {
    s.stress.sxx[i] = -2e4 - 1e3 * i;
    s.stress.syy[i] = -5e4;
    s.stress.szz[i] = -3e4;
    s.stress.sxy[i] = 2e3 * std::sin(i);
    if (mode == sph::Mode::CamClay) {
      s.stress.pc[i] = 8e4;
      s.stress.void_ratio[i] = 1.0;
    }
    s.rho[i] = 2000.0;
  }
  return s;
}

std::vector<sph::physics::VelocityGradient> gradients(int n) {
  std::vector<sph::physics::VelocityGradient> L(n);
  for (int i = 0; i < n; ++i) L[i] = {15.0 * std::sin(3.0 * i), 25.0 * std::cos(i), -10.0 * std::sin(i), -20.0};
  return L;
}

}  // namespace

TEST(ConstitutiveLaw, APhaseUpdateIsThePointwiseLawAtEachParticle) {
  using sph::physics::RotationScheme;
  const int n = 40;
  const double dt = 1e-3;
  for (sph::Mode mode : {sph::Mode::Elastic, sph::Mode::DruckerPrager, sph::Mode::CamClay}) {
    const sph::Parameters p = material(mode);
    const auto law = sph::terms::make_constitutive_law<2>(p);
    sph::ParticleSet s = phase(mode, n);
    const sph::ParticleSet before = s;
    std::vector<char> skip(n, 0);
    skip[7] = skip[31] = 1;
    const auto L = gradients(n);
    const int plastic = law->update(s.stress, L, skip, dt, RotationScheme::Strang);
    const auto el = sph::physics::elastic_moduli(p.young, p.poisson);
    const auto dp = sph::physics::make_drucker_prager(p.young, p.poisson, p.friction_angle,
                                                      p.cohesion, p.dilatancy_angle, p.tension_cutoff);
    auto cc = sph::physics::make_cam_clay(p.mcc_lambda, p.mcc_kappa, p.mcc_M, p.poisson);
    cc.p_min = std::max(1.0, 1e-6 * p.mcc_p0);
    int yielded = 0;
    for (int i = 0; i < n; ++i) {
      if (skip[i]) {
        EXPECT_EQ(s.stress.sxx[i], before.stress.sxx[i]);
        EXPECT_EQ(s.stress.exx[i], 0.0);
        continue;
      }
      const sph::physics::Stress2 s0 = sph::physics::stress_at<2>(before.stress, i);
      double pc = 0, e = 0;
      const sph::physics::Stress2 s1 = sph::physics::jaumann_step(
          s0, L[i], dt, RotationScheme::Strang,
          [&](const sph::physics::Stress2& a, const sph::physics::Strain2& de) {
            if (mode == sph::Mode::Elastic) return sph::physics::linear_elastic_update(el, a, de);
            if (mode == sph::Mode::DruckerPrager) {
              const auto r = sph::physics::drucker_prager_update(dp, a, de);
              yielded += r.kind != sph::physics::DPReturn::Elastic;
              return r.stress;
            }
            sph::physics::CamClayState in;
            in.pc = before.stress.pc[i];
            in.e = before.stress.void_ratio[i];
            in.stress = a;
            const auto r = sph::physics::modified_cam_clay_update(cc, in, de);
            pc = r.state.pc;
            e = r.state.e;
            yielded += r.plastic;
            return r.state.stress;
          });
      EXPECT_EQ(s.stress.sxx[i], s1.xx) << sph::mode_name(mode) << " " << i;
      EXPECT_EQ(s.stress.sxy[i], s1.xy) << i;
      EXPECT_EQ(s.stress.szz[i], s1.zz) << i;
      EXPECT_EQ(s.stress.exx[i], L[i].xx * dt) << i;
      if (mode == sph::Mode::CamClay) {
        EXPECT_EQ(s.stress.pc[i], pc);
        EXPECT_EQ(s.stress.void_ratio[i], e);
      }
    }
    EXPECT_EQ(plastic, yielded) << sph::mode_name(mode);
    if (mode != sph::Mode::Elastic) {
      EXPECT_GT(plastic, 0) << sph::mode_name(mode);
    }
  }
}

TEST(ConstitutiveLaw, WaveSpeedOfTheStiffness) {
  const sph::Parameters p = material(sph::Mode::DruckerPrager);
  const auto law = sph::terms::make_constitutive_law<2>(p);
  sph::ParticleSet s = phase(sph::Mode::DruckerPrager, 3);
  std::vector<double> c;
  const double cmax = law->wave_speed(s, s.rho, c);
  const auto el = sph::physics::elastic_moduli(p.young, p.poisson);
  EXPECT_DOUBLE_EQ(cmax, std::sqrt((el.K + 4.0 * el.G / 3.0) / p.density));
  EXPECT_EQ(c, std::vector<double>(3, cmax));
  EXPECT_FALSE(law->wave_speed_varies());
  // Cam-Clay: stiffer where the mean stress is larger, taken again each step.
  const auto mcc = sph::terms::make_constitutive_law<2>(material(sph::Mode::CamClay));
  sph::ParticleSet t = phase(sph::Mode::CamClay, 3);
  mcc->wave_speed(t, t.rho, c);
  EXPECT_TRUE(mcc->wave_speed_varies());
  EXPECT_LT(c[0], c[2]);   // sxx -2e4 at 0, -2.2e4 at 2
  EXPECT_THROW(sph::terms::make_constitutive_law<2>(material(sph::Mode::Water)), std::logic_error);
}

// The soil-water skeleton: elastic at the modulus its accumulated shear strain has decayed to
// (E / (1 + gamma / gamma_r)), gamma growing by the deviatoric increment; Drucker-Prager on top
// when the scene gives a friction angle; the wave speed follows the decay.
TEST(ConstitutiveLaw, TheSkeletonDecaysWithItsShearStrain) {
  using sph::physics::RotationScheme;
  const int n = 20;
  const double dt = 1e-3;
  for (double phi : {0.0, 30.0}) {
    sph::Parameters p = material(sph::Mode::SoilWater);
    p.friction_angle = phi;
    p.cohesion = phi > 0 ? 1e3 : 0.0;
    p.shear_strain_reference = 1e-3;
    const auto law = sph::terms::make_constitutive_law<2>(p);
    EXPECT_NE(law->describe().find("Hardin and Drnevich"), std::string::npos) << law->describe();
    EXPECT_EQ(law->describe().find("Drucker-Prager") != std::string::npos, phi > 0);
    sph::ParticleSet s = phase(sph::Mode::DruckerPrager, n);
    for (int i = 0; i < n; ++i) {
      s.stress.plastic_strain[i] = 1e-4 * i;   // gamma 0 .. 1.9e-3
      s.pmat[i] = 2;                           // soil
    }
    const sph::ParticleSet before = s;
    const std::vector<char> skip(n, 0);
    const auto L = gradients(n);
    law->update(s.stress, L, skip, dt, RotationScheme::Strang);
    for (int i = 0; i < n; ++i) {
      const double gamma = before.stress.plastic_strain[i];
      const auto el = sph::physics::elastic_moduli(p.young / (1.0 + gamma / 1e-3), p.poisson);
      auto dp = sph::physics::make_drucker_prager(p.young, p.poisson, 30.0, 1e3, 0.0, 0.0);
      dp.elastic = el;
      double dgamma = 0.0;
      const sph::physics::Stress2 s1 = sph::physics::jaumann_step(
          sph::physics::stress_at<2>(before.stress, i), L[i], dt, RotationScheme::Strang,
          [&](const sph::physics::Stress2& a, const sph::physics::Strain2& de) {
            dgamma = std::sqrt(2.0 * sph::physics::contract(sph::physics::strain_deviator(de)));
            return phi > 0 ? sph::physics::drucker_prager_update(dp, a, de).stress
                           : sph::physics::linear_elastic_update(el, a, de);
          });
      EXPECT_EQ(s.stress.sxx[i], s1.xx) << phi << " " << i;
      EXPECT_EQ(s.stress.sxy[i], s1.xy) << phi << " " << i;
      EXPECT_EQ(s.stress.plastic_strain[i], gamma + dgamma) << i;
      EXPECT_GT(dgamma, 0.0);
    }
    // The wave speed follows the decay: the particle strained most is the slowest (gamma 1.9e-3:
    // E / 2.9, the speed / 1.7).
    EXPECT_TRUE(law->wave_speed_varies());
    std::vector<double> c;
    const double cmax = law->wave_speed(before, before.rho, c);
    EXPECT_EQ(cmax, c[0]);
    EXPECT_GT(c[0], 0.0);
    EXPECT_LT(c[n - 1], 0.7 * c[0]);
  }
}
