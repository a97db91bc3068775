// The soil-water scheme's terms: which terms a scene gets, in which order and stage, and that
// each writes its own phase only.
#include "sph/terms/soil_water_terms.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "../support/saturated_block.h"
#include "sph/geometry/discretize.h"
#include "sph/io/scene_file.h"
#include "sph/kernels/kernels.h"
#include "sph/model/initial_state.h"
#include "sph/neighbors/cell_search.h"

namespace {

using sph::terms::Stage;

using Built = sph::testing::SoilWaterBlock;

Built saturated_block(const std::string& extra) {
  return sph::testing::saturated_block(extra, 0.15);
}

sph::terms::MixtureTermListOf<2> list(const Built& b, const sph::physics::TaitEOS& eos) {
  sph::terms::SoilWaterMaterialOf<2> m{eos,
                                       {b.p.av_alpha, b.p.av_beta, b.p.av_eps, b.p.smoothing_length},
                                       {b.p.artificial_viscosity, 0.0, 0.01, b.p.smoothing_length},
                                       {},
                                       {},
                                       (1 - b.p.porosity) * b.p.soil_density};
  return sph::terms::soil_water_terms<2>(b.p, m);
}

std::vector<std::string> names(const sph::terms::MixtureTermListOf<2>& t) {
  std::vector<std::string> out;
  for (const auto& term : t) out.push_back(term->describe().substr(0, 14));
  return out;
}

}  // namespace

TEST(SoilWaterTerms, TheListFollowsTheScene) {
  const sph::physics::TaitEOS eos{1000.0, 20.0, 7.0};
  Built all = saturated_block("density_diffusion 0.1\nartificial_viscosity 0.05");
  const auto t = list(all, eos);
  EXPECT_EQ(names(t), (std::vector<std::string>{"water: continu", "soil: continui",
                                                "water: delta-S", "water: Tait (6", "walls: effecti",
                                                "water: -grad p", "soil: - grad p", "soil: div sigm",
                                                "soil: Monaghan", "water: Monagha"}));
  const Stage stages[] = {Stage::DensityRate, Stage::DensityRate, Stage::DensityRate,
                          Stage::State,       Stage::State,       Stage::Force,
                          Stage::Force,       Stage::Force,       Stage::Force,
                          Stage::Force};
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_EQ(t[k]->stage(), stages[k]) << k;
  for (const auto& term : t) EXPECT_NE(sph::terms::term_line(*term).find(" -> "), std::string::npos);
  Built bare = saturated_block("density_diffusion 0\nartificial_viscosity 0\nav_alpha 0\nav_beta 0");
  EXPECT_EQ(names(list(bare, eos)),
            (std::vector<std::string>{"water: continu", "soil: continui", "water: Tait (6",
                                      "walls: effecti", "water: -grad p", "soil: - grad p",
                                      "soil: div sigm"}));
}

// Each phase's terms write their phase's rates only, and the water's pressure comes from its
// intrinsic density (rho / n), not from its partial density.
TEST(SoilWaterTerms, EachTermWritesItsOwnPhase) {
  Built b = saturated_block("artificial_viscosity 0.05");
  sph::ParticleSet& s = b.s;
  const int n = s.size();
  const sph::physics::TaitEOS eos{1000.0, 20.0, 7.0};
  sph::kernels::Kernel2 kernel;
  ASSERT_TRUE(sph::kernels::make_kernel(b.p.kernel, b.p.smoothing_length, kernel));
  sph::neighbors::NeighborRows rows;
  sph::neighbors::cell_search(s.x, sph::kernels::support_of(kernel), rows);
  // The three lists by phase (as the scheme splits them).
  std::vector<char> phase(n, sph::terms::kWallPhase);
  for (int i = 0; i < n; ++i)
    if (!s.is_boundary(i)) phase[i] = s.pmat[i] == 1 ? sph::terms::kWaterPhase : sph::terms::kSoilPhase;
  sph::neighbors::PairList water, soil, cross;
  const sph::neighbors::PairSplit split{&phase, 3, {-1, 0, 1, 0, 0, 2, 1, 2, 1}};
  sph::neighbors::PairList* lists[3] = {&water, &soil, &cross};
  sph::neighbors::build_pairs(s.x, rows, kernel, split, lists, 3);
  std::vector<char> wm(n), sm(n), bm(n);
  for (int i = 0; i < n; ++i) {
    wm[i] = phase[i] == sph::terms::kWaterPhase;
    sm[i] = phase[i] == sph::terms::kSoilPhase;
    bm[i] = phase[i] == sph::terms::kWallPhase;
  }
  std::vector<double> nloc(n, 1.0), rho_w(n), m_s(s.m), rho_s(n), c(n, 20.0), drho(n, 0.0);
  for (int i = 0; i < n; ++i) {
    if (phase[i] == sph::terms::kWaterPhase && s.x[i].y < 0.1) nloc[i] = b.p.porosity;
    rho_w[i] = phase[i] == sph::terms::kWaterPhase ? s.rho[i] / nloc[i] : 1000.0;
    rho_s[i] = std::max(s.rho[i], 1.0);
  }
  std::vector<sph::Vec2> v_seen(s.v), acc(n);
  for (int i = 0; i < n; ++i)
    if (!bm[i]) s.v[i] = v_seen[i] = {0.01 * std::sin(13.0 * i), 0.01 * std::cos(7.0 * i)};
  sph::terms::MixtureOf<2> mx{s,  water, soil, cross, phase, wm,  sm,  bm,           nloc,
                              rho_w, m_s, rho_s, v_seen, c,   drho, acc, {0.0, -9.8}, true};
  const auto t = list(b, eos);
  for (const auto& term : t) {
    std::fill(drho.begin(), drho.end(), 0.0);
    std::fill(acc.begin(), acc.end(), sph::Vec2{});
    term->apply(mx);
    const std::string d = term->describe();
    const bool water_term = d.rfind("water", 0) == 0, soil_term = d.rfind("soil", 0) == 0;
    int touched = 0;
    for (int i = 0; i < n; ++i) {
      const bool moved = drho[i] != 0.0 || acc[i].x != 0.0 || acc[i].y != 0.0;
      touched += moved;
      if (water_term) {
        EXPECT_FALSE(moved && !wm[i]) << d << " wrote particle " << i;
      }
      if (soil_term) {
        EXPECT_FALSE(moved && !sm[i]) << d << " wrote particle " << i;
      }
    }
    if (term->stage() != Stage::State) {
      EXPECT_GT(touched, 0) << d;
    }
  }
  // The pore water's pressure follows its intrinsic density.
  for (int i = 0; i < n; ++i)
    if (wm[i]) {
      EXPECT_DOUBLE_EQ(s.p[i], sph::physics::tait_pressure(eos, rho_w[i])) << i;
    }
}
