#pragma once
// The delta-SPH density diffusion of Molteni and Colagrossi (2009) with the hydrostatic part
// removed (physics/density_diffusion_molteni2009.h), added to the density rate. Its parameter:
// delta (DELTASPH).
#include "sph/terms/term.h"

namespace sph::terms {

template <int D>
class DensityDiffusionOf : public TermOf<D> {
 public:
  DensityDiffusionOf(double delta, const FluidOf<D>& fluid) : delta_(delta), fluid_(fluid) {}
  Stage stage() const override { return Stage::DensityRate; }
  std::string describe() const override;
  std::string reads() const override { return "m rho x"; }
  std::string writes() const override { return "drho"; }
  void apply(RatesOf<D>& r) override;

 private:
  double delta_;
  const FluidOf<D>& fluid_;
};

extern template class DensityDiffusionOf<2>;
extern template class DensityDiffusionOf<3>;

}  // namespace sph::terms
