#pragma once
// Monaghan's artificial viscosity, book eqs. 2.60-2.64 (physics/artificial_viscosity_monaghan.h),
// with the fluid's sound speed as the signal speed, added to the material's acceleration. Its
// parameter: alpha (the linear coefficient; beta 0).
#include "sph/physics/artificial_viscosity_monaghan.h"
#include "sph/terms/term.h"

namespace sph::terms {

template <int D>
class ArtificialViscosityOf : public TermOf<D> {
 public:
  ArtificialViscosityOf(double alpha, const FluidOf<D>& fluid)
      : av_{alpha, 0.0, 0.01, fluid.h}, fluid_(fluid) {}
  Stage stage() const override { return Stage::Force; }
  std::string describe() const override {
    return "Monaghan artificial viscosity alpha " + term_number(av_.a) + " (2.60-2.64)";
  }
  std::string reads() const override { return "m rho v"; }
  std::string writes() const override { return "acc"; }
  void apply(RatesOf<D>& r) override;

 private:
  physics::MonaghanViscosity av_;
  const FluidOf<D>& fluid_;
  std::vector<double> c_;   // the signal speed per particle: c0
};

extern template class ArtificialViscosityOf<2>;
extern template class ArtificialViscosityOf<3>;

}  // namespace sph::terms
