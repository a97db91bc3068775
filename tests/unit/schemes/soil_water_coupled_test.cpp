// The soil-water coupled scheme (NNB = 3): its stable step follows the skeleton's decayed
// modulus (book 6.2.3: "the elastic module decayed").
#include "sph/schemes/soil_water_coupled.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../support/saturated_block.h"
#include "sph/geometry/discretize.h"
#include "sph/io/scene_file.h"
#include "sph/model/build_scheme.h"
#include "sph/model/initial_state.h"

namespace {

using Built = sph::testing::SoilWaterBlock;
using sph::testing::saturated_block;

// 0.4 h / (c + |v|) at rest.
double cfl(const Built& b, double c) { return 0.4 * b.p.smoothing_length / c; }

}  // namespace

TEST(SoilWaterCoupled, StableStepFollowsTheDecayedModulus) {
  Built b = saturated_block("shear_strain_reference 1e-6");
  auto scheme = sph::model::build_scheme(b.p);
  scheme->prepare(b.s, 0.0);
  // The skeleton's P-wave speed at E: sqrt((K + 4 G / 3) / ((1 - n) rho_s)).
  const double E = 1e7, nu = 0.3, rho = 0.6 * 2650.0;
  const double c_full = std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / rho);
  const sph::schemes::StepBound at_rest = scheme->stable_step(b.s);
  EXPECT_NEAR(at_rest.dt, cfl(b, c_full), 1e-9 * at_rest.dt) << at_rest.limit;
  EXPECT_NE(std::string(at_rest.limit).find("soil elastic wave"), std::string::npos) << at_rest.limit;

  // Every soil particle strained to gamma = 3e-5: the modulus is E / 31, the speed c / sqrt(31).
  int last_soil = -1;
  for (int i = 0; i < b.s.size(); ++i)
    if (!b.s.is_boundary(i) && b.s.pmat[i] == 2) b.s.stress.plastic_strain[i] = 3e-5, last_soil = i;
  ASSERT_GE(last_soil, 0);
  const sph::schemes::StepBound strained = scheme->stable_step(b.s);
  EXPECT_NEAR(strained.dt, cfl(b, c_full / std::sqrt(31.0)), 1e-9 * strained.dt) << strained.limit;
  EXPECT_NE(std::string(strained.limit).find("decayed modulus"), std::string::npos) << strained.limit;

  // One particle still at its initial modulus bounds the step as before.
  b.s.stress.plastic_strain[last_soil] = 0.0;
  EXPECT_NEAR(scheme->stable_step(b.s).dt, at_rest.dt, 1e-12);

  // Strained far (gamma = 0.1): the water's sound speed bounds the step, never more.
  for (int i = 0; i < b.s.size(); ++i)
    if (!b.s.is_boundary(i) && b.s.pmat[i] == 2) b.s.stress.plastic_strain[i] = 0.1;
  const sph::schemes::StepBound soft = scheme->stable_step(b.s);
  EXPECT_NE(std::string(soft.limit).find("water sound speed"), std::string::npos) << soft.limit;
  EXPECT_GT(soft.dt, 4 * at_rest.dt);
}

TEST(SoilWaterCoupled, WithoutDecayTheModulusBoundsTheStepWhateverTheStrain) {
  Built b = saturated_block("");
  auto scheme = sph::model::build_scheme(b.p);
  scheme->prepare(b.s, 0.0);
  const sph::schemes::StepBound at_rest = scheme->stable_step(b.s);
  for (int i = 0; i < b.s.size(); ++i)
    if (!b.s.is_boundary(i) && b.s.pmat[i] == 2) b.s.stress.plastic_strain[i] = 0.1;
  EXPECT_EQ(scheme->stable_step(b.s).dt, at_rest.dt);
}

// The scheme's health: the water's intrinsic density at fc's start is within 1 % (level below
// 1); compressed by 10 % at one particle the run warns (level 2), naming that particle.
TEST(SoilWaterCoupled, HealthNamesRunawayWater) {
  Built b = saturated_block("");
  auto scheme = sph::model::build_scheme(b.p);
  scheme->prepare(b.s, 0.0);
  const sph::schemes::Health sound = scheme->health(b.s);
  EXPECT_LT(sound.level, 0.2);
  EXPECT_TRUE(sound.what.empty());
  int water = -1;
  for (int i = 0; i < b.s.size() && water < 0; ++i)
    if (!b.s.is_boundary(i) && b.s.pmat[i] == 1 && b.s.x[i].y > 0.05) water = i;
  ASSERT_GE(water, 0);
  b.s.rho[water] *= 1.1;
  scheme->prepare(b.s, 0.0);
  const sph::schemes::Health bad = scheme->health(b.s);
  EXPECT_GT(bad.level, 1.8);
  EXPECT_LT(bad.level, 2.2);
  EXPECT_NE(bad.what.find("intrinsic density"), std::string::npos) << bad.what;
  EXPECT_NE(bad.what.find("particle " + std::to_string(b.s.id[water])), std::string::npos) << bad.what;
}

TEST(SoilWaterCoupled, HealthNamesAWaterParticleFasterThanATenthOfTheSoundSpeed) {
  // One step with a pore water particle set moving at 0.2 c0: its density hardly changes in
  // one step, but its speed is twice what a weakly compressible water allows.
  const double c0 = 20.0;
  Built b = saturated_block("sound_speed 20");
  auto scheme = sph::model::build_scheme(b.p);
  scheme->prepare(b.s, 0.0);
  int water = -1;
  for (int i = 0; i < b.s.size() && water < 0; ++i)
    if (!b.s.is_boundary(i) && b.s.pmat[i] == 1 && b.s.x[i].y > 0.05) water = i;
  ASSERT_GE(water, 0);
  b.s.v[water].x = 0.2 * c0;
  sph::schemes::StepReport report;
  scheme->advance(b.s, 1e-6, 1, 0.0, report);
  const sph::schemes::Health bad = scheme->health(b.s);
  EXPECT_GT(bad.level, 1.5) << bad.what;
  EXPECT_NE(bad.what.find("% of the sound speed"), std::string::npos) << bad.what;
  EXPECT_NE(bad.what.find("particle " + std::to_string(b.s.id[water])), std::string::npos) << bad.what;
}
