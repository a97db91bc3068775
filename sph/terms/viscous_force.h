#pragma once
// The laminar viscous force of Morris, Fox and Zhu (1997), book eq. 2.29, with the no-slip
// walls of eqs. 2.117-2.120 (physics/viscosity_morris.h), for a fluid of one viscosity, added
// to the acceleration. Its parameters: the pair form (VISCFORM: morris or central), the wall
// pair's viscosity (WALLMU) and the no-slip factor's cap (BETAMAX).
#include "sph/terms/term.h"

namespace sph::terms {

template <int D>
class ViscousForceOf : public TermOf<D> {
 public:
  ViscousForceOf(const FluidOf<D>& fluid, double beta_max, bool central, bool mirror_walls)
      : fluid_(fluid), beta_max_(beta_max), central_(central), mirror_walls_(mirror_walls) {}
  Stage stage() const override { return Stage::Force; }
  std::string describe() const override;
  std::string reads() const override { return "m rho v"; }
  std::string writes() const override { return "acc, gauge forces"; }
  void apply(RatesOf<D>& r) override;

 private:
  const FluidOf<D>& fluid_;
  double beta_max_;
  bool central_, mirror_walls_;
  std::vector<double> mu_;   // the fluid's viscosity per particle
};

extern template class ViscousForceOf<2>;
extern template class ViscousForceOf<3>;

}  // namespace sph::terms
