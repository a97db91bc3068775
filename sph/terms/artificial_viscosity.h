#pragma once
// Monaghan's artificial viscosity, book eqs. 2.60-2.64 (physics/artificial_viscosity_monaghan.h),
// added to the material's acceleration with the signal speed, densities and velocities of the
// evaluation (the water: c0; a solid: its elastic wave speed, and the walls' presented
// velocity). Its parameters: the linear and quadratic coefficients and the singularity guard
// (the water: ALPHA with beta 0; the solid: AVALPHA, AVBETA, AVEPS).
#include "sph/physics/artificial_viscosity_monaghan.h"
#include "sph/terms/term.h"

namespace sph::terms {

template <int D>
class ArtificialViscosityOf : public TermOf<D> {
 public:
  explicit ArtificialViscosityOf(const physics::MonaghanViscosity& av) : av_(av) {}
  Stage stage() const override { return Stage::Force; }
  std::string describe() const override;
  std::string reads() const override { return "m rho v c"; }
  std::string writes() const override { return "acc"; }
  void apply(RatesOf<D>& r) override;

 private:
  physics::MonaghanViscosity av_;
};

extern template class ArtificialViscosityOf<2>;
extern template class ArtificialViscosityOf<3>;

}  // namespace sph::terms
