#pragma once
// The walls' pressure and density for the weakly compressible water: the kernel average of the
// material's pressure carried hydrostatically to each wall particle, and its density by the
// equation of state (Adami, Hu and Adams 2012; physics/wall_pressure_adami2012.h).
#include "sph/terms/term.h"

namespace sph::terms {

template <int D>
class WallPressureOf : public TermOf<D> {
 public:
  explicit WallPressureOf(const FluidOf<D>& fluid) : fluid_(fluid) {}
  Stage stage() const override { return Stage::State; }
  std::string describe() const override {
    return "walls: pressure extrapolated from the material, hydrostatic (Adami 2012)";
  }
  std::string reads() const override { return "p rho x"; }
  std::string writes() const override { return "p rho (walls)"; }
  void apply(RatesOf<D>& r) override;

 private:
  const FluidOf<D>& fluid_;
};

extern template class WallPressureOf<2>;
extern template class WallPressureOf<3>;

}  // namespace sph::terms
