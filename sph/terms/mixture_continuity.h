#pragma once
// Continuity (book eq. 2.55) of one phase's partial density in the soil-water scheme, in the
// volume form d rho_i / dt = rho_i sum_j V_j (v_i - v_j) . grad W_ij over the phase's own list,
// V_j the mixture volume of j as the phase sees it: the water's n rho_w with the walls at their
// Tait density, the soil's (1 - n) rho_s with the walls soil-like and their presented velocity.
#include "sph/terms/mixture_term.h"

namespace sph::terms {

template <int D>
class PhaseContinuityOf : public MixtureTermOf<D> {
 public:
  explicit PhaseContinuityOf(MixturePhase phase) : phase_(phase) {}
  Stage stage() const override { return Stage::DensityRate; }
  std::string describe() const override;
  std::string reads() const override { return phase_ == kWaterPhase ? "m rho v" : "m rho v (walls presented)"; }
  std::string writes() const override { return "drho"; }
  void apply(MixtureOf<D>& m) override;

 private:
  MixturePhase phase_;
};

extern template class PhaseContinuityOf<2>;
extern template class PhaseContinuityOf<3>;

}  // namespace sph::terms
