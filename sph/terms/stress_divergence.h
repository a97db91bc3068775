#pragma once
// The divergence of the stress, book eq. 2.59 (physics/stress_divergence.h): the symmetric
// form, or with each particle's stress times its kernel-gradient correction (the adjoint of
// the corrected velocity gradient, Bonet and Lok 1999; STRDIV corrected). The first force
// term of the solid scheme.
#include "sph/physics/kernel_correction.h"
#include "sph/terms/term.h"

namespace sph::terms {

template <int D>
class StressDivergenceOf : public TermOf<D> {
 public:
  // corrections: null for the symmetric form, else the scheme's correction matrices of the
  // step (computed once for the divergence and the velocity gradient).
  explicit StressDivergenceOf(const std::vector<physics::CorrectionMatrix<D>>* corrections)
      : C_(corrections) {}
  Stage stage() const override { return Stage::Force; }
  std::string describe() const override {
    return C_ ? "stress divergence (2.59), kernel-gradient corrected (Bonet and Lok 1999)"
              : "stress divergence, symmetric form (2.59)";
  }
  std::string reads() const override { return "m rho sxx syy szz sxy"; }
  std::string writes() const override { return "acc"; }
  void apply(RatesOf<D>& r) override;

 private:
  const std::vector<physics::CorrectionMatrix<D>>* C_;
  std::vector<physics::CorrectionMatrix<D>> P_;   // sigma C / rho^2 of each particle (work)
};

extern template class StressDivergenceOf<2>;
extern template class StressDivergenceOf<3>;

}  // namespace sph::terms
