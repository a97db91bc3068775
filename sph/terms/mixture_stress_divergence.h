#pragma once
// The skeleton's effective-stress divergence in the soil-water scheme (book eq. 2.59, the
// symmetric form of physics/stress_divergence.h) over the soil's list, the walls soil-like
// with their extrapolated stress; and Monaghan's artificial viscosity (eqs. 2.60-2.64) of one
// phase over its own list (the soil with the walls' presented velocity and the skeleton's
// wave speed, the water with its sound speed).
#include "sph/physics/artificial_viscosity_monaghan.h"
#include "sph/terms/mixture_term.h"

namespace sph::terms {

template <int D>
class MixtureStressDivergenceOf : public MixtureTermOf<D> {
 public:
  Stage stage() const override { return Stage::Force; }
  std::string describe() const override { return "soil: div sigma' (2.59)"; }
  std::string reads() const override { return "m rho stress (soil, walls)"; }
  std::string writes() const override { return "acc (soil)"; }
  void apply(MixtureOf<D>& m) override;
};

template <int D>
class PhaseArtificialViscosityOf : public MixtureTermOf<D> {
 public:
  PhaseArtificialViscosityOf(MixturePhase phase, const physics::MonaghanViscosity& av)
      : phase_(phase), av_(av) {}
  Stage stage() const override { return Stage::Force; }
  std::string describe() const override;
  std::string reads() const override { return "m rho v c"; }
  std::string writes() const override { return phase_ == kWaterPhase ? "acc (water)" : "acc (soil)"; }
  void apply(MixtureOf<D>& m) override;

 private:
  MixturePhase phase_;
  physics::MonaghanViscosity av_;
};

extern template class MixtureStressDivergenceOf<2>;
extern template class MixtureStressDivergenceOf<3>;
extern template class PhaseArtificialViscosityOf<2>;
extern template class PhaseArtificialViscosityOf<3>;

}  // namespace sph::terms
