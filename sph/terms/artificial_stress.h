#pragma once
// Monaghan's (2000) artificial stress against the tensile instability of solids
// (physics/artificial_stress_monaghan2000.h), added to the acceleration. Its parameters:
// epsilon (ASTRESS), n = 4, and W(dx, h).
#include "sph/physics/artificial_stress_monaghan2000.h"
#include "sph/terms/term.h"

namespace sph::terms {

template <int D>
class ArtificialStressOf : public TermOf<D> {
 public:
  explicit ArtificialStressOf(const physics::ArtificialStress& as) : as_(as) {}
  Stage stage() const override { return Stage::Force; }
  std::string describe() const override {
    return "artificial stress epsilon " + term_number(as_.epsilon) + ", n 4 (Monaghan 2000)";
  }
  std::string reads() const override { return "m rho sxx syy szz sxy"; }
  std::string writes() const override { return "acc"; }
  void apply(RatesOf<D>& r) override;

 private:
  physics::ArtificialStress as_;
  std::vector<physics::ArtificialStressTerm<D>> R_;   // the term of each particle (work)
};

extern template class ArtificialStressOf<2>;
extern template class ArtificialStressOf<3>;

}  // namespace sph::terms
