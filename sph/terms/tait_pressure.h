#pragma once
// The pressure of the weakly compressible water from its density, the Tait equation of state
// of book eq. 6.2 (physics/equation_of_state_tait.h), for every material particle.
#include "sph/terms/term.h"

namespace sph::terms {

template <int D>
class TaitPressureOf : public TermOf<D> {
 public:
  // from_column: c0 was set from the column (SOUND 0), which the line says.
  TaitPressureOf(const FluidOf<D>& fluid, bool from_column) : fluid_(fluid), from_column_(from_column) {}
  Stage stage() const override { return Stage::State; }
  std::string describe() const override;
  std::string reads() const override { return "rho"; }
  std::string writes() const override { return "p"; }
  void apply(RatesOf<D>& r) override;

 private:
  const FluidOf<D>& fluid_;
  bool from_column_;
};

extern template class TaitPressureOf<2>;
extern template class TaitPressureOf<3>;

}  // namespace sph::terms
