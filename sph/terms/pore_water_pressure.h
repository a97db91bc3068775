#pragma once
// The pore water's pressure in the soil-water scheme: the Tait equation (book eq. 6.2) on the
// water's intrinsic density rho / n, and the walls' pressure from the water next to them
// (Adami et al. 2012, physics/wall_pressure_adami2012.h).
#include "sph/physics/equation_of_state_tait.h"
#include "sph/terms/mixture_term.h"

namespace sph::terms {

template <int D>
class PoreWaterPressureOf : public MixtureTermOf<D> {
 public:
  explicit PoreWaterPressureOf(const physics::TaitEOS& eos) : eos_(eos) {}
  Stage stage() const override { return Stage::State; }
  std::string describe() const override;
  std::string reads() const override { return "rho (water, intrinsic)"; }
  std::string writes() const override { return "p (water, walls)"; }
  void apply(MixtureOf<D>& m) override;

 private:
  const physics::TaitEOS& eos_;   // the scheme's: c0 resolved at its start
};

extern template class PoreWaterPressureOf<2>;
extern template class PoreWaterPressureOf<3>;

}  // namespace sph::terms
