#pragma once
// The pressure force in the symmetric form of book eq. 2.22 (physics/pressure_gradient.h),
// with the force on the gauges. It sets the material's acceleration, so it is the first force
// term of a list.
#include "sph/terms/term.h"

namespace sph::terms {

template <int D>
class PressureForceOf : public TermOf<D> {
 public:
  Stage stage() const override { return Stage::Force; }
  std::string describe() const override { return "pressure gradient, symmetric form (2.22)"; }
  std::string reads() const override { return "m rho p"; }
  std::string writes() const override { return "acc, gauge forces"; }
  void apply(RatesOf<D>& r) override;
};

extern template class PressureForceOf<2>;
extern template class PressureForceOf<3>;

}  // namespace sph::terms
