#pragma once
// delta-SPH density diffusion (Molteni and Colagrossi 2009; DDIFF) on the water's intrinsic
// density in the soil-water scheme, the partial density taking its share n of it: inside the
// soil the water's volumes m / rho_w are n times the mixture's, so the term is n times weaker
// there.
#include "sph/physics/equation_of_state_tait.h"
#include "sph/terms/mixture_term.h"

namespace sph::terms {

template <int D>
class MixtureDensityDiffusionOf : public MixtureTermOf<D> {
 public:
  // eos: the scheme's (c0 resolved at its start); rho0 the water's reference density.
  MixtureDensityDiffusionOf(double delta, double h, const physics::TaitEOS& eos, double rho0)
      : delta_(delta), h_(h), eos_(eos), rho0_(rho0) {}
  Stage stage() const override { return Stage::DensityRate; }
  std::string describe() const override;
  std::string reads() const override { return "m rho (water, intrinsic)"; }
  std::string writes() const override { return "drho"; }
  void apply(MixtureOf<D>& m) override;

 private:
  double delta_, h_;
  const physics::TaitEOS& eos_;
  double rho0_;
  std::vector<double> diffusion_;
};

extern template class MixtureDensityDiffusionOf<2>;
extern template class MixtureDensityDiffusionOf<3>;

}  // namespace sph::terms
