#pragma once
// The walls' effective stress in the soil-water scheme, extrapolated from the soil next to
// them (Adami et al. 2012 / Bui 2021, physics/wall_stress_extrapolation.h) along the skeleton's
// buoyant weight (its own weight when the scene has no water), with the head gradient's
// seepage force on the skeleton carried by the walls as shear.
#include "sph/terms/mixture_term.h"

namespace sph::terms {

template <int D>
class WallEffectiveStressOf : public MixtureTermOf<D> {
 public:
  // buoyancy 1 - rho_w / rho_s; seepage the head gradient's pull per unit of the skeleton's
  // partial density [m/s2].
  WallEffectiveStressOf(double buoyancy, Vec<D> seepage) : buoyancy_(buoyancy), seepage_(seepage) {}
  Stage stage() const override { return Stage::State; }
  std::string describe() const override {
    return "walls: effective stress extrapolated from the soil (Adami 2012 / Bui 2021)";
  }
  std::string reads() const override { return "m rho stress (soil)"; }
  std::string writes() const override { return "stress (walls)"; }
  void apply(MixtureOf<D>& m) override;

 private:
  double buoyancy_;
  Vec<D> seepage_;
};

extern template class WallEffectiveStressOf<2>;
extern template class WallEffectiveStressOf<3>;

}  // namespace sph::terms
