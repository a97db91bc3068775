// The force terms of the solid scheme: which a scene gets and in which order.
#include "sph/terms/solid_terms.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

std::vector<std::string> heads(const sph::terms::TermListOf<2>& t) {
  std::vector<std::string> out;
  for (const auto& term : t) {
    EXPECT_EQ(term->stage(), sph::terms::Stage::Force);
    out.push_back(term->describe().substr(0, 24));
  }
  return out;
}

}  // namespace

TEST(SolidTerms, TheListFollowsTheScene) {
  sph::Parameters p;
  p.mode = sph::Mode::DruckerPrager;
  p.smoothing_length = 0.012;
  p.av_alpha = 0.1;
  p.av_beta = 0.0;
  p.artificial_stress = 0.3;
  std::vector<sph::physics::CorrectionMatrix<2>> C;
  EXPECT_EQ(heads(sph::terms::solid_terms<2>(p, 1.0, &C)),
            (std::vector<std::string>{"stress divergence, symme", "Monaghan artificial visc",
                                      "artificial stress epsilo"}));
  p.stress_divergence = "corrected";
  p.av_alpha = 0.0;
  p.artificial_stress = 0.0;
  const auto t = sph::terms::solid_terms<2>(p, 1.0, &C);
  EXPECT_EQ(heads(t), (std::vector<std::string>{"stress divergence (2.59)"}));
  EXPECT_NE(t[0]->describe().find("corrected"), std::string::npos);
}
