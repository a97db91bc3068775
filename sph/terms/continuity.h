#pragma once
// The continuity equation in rate form, book eq. 2.55 (physics/continuity_rate.h): it sets
// the density rate, so it is the first density-rate term of a list. It reads the velocities
// of the evaluation (a solid's walls: their presented velocity).
#include "sph/terms/term.h"

namespace sph::terms {

template <int D>
class ContinuityOf : public TermOf<D> {
 public:
  Stage stage() const override { return Stage::DensityRate; }
  std::string describe() const override { return "continuity, rate form (2.55)"; }
  std::string reads() const override { return "m v"; }
  std::string writes() const override { return "drho"; }
  void apply(RatesOf<D>& r) override;
};

extern template class ContinuityOf<2>;
extern template class ContinuityOf<3>;

}  // namespace sph::terms
