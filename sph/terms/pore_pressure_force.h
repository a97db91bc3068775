#pragma once
// The pore pressure's force on each phase of the soil-water scheme (per unit volume of the
// mixture: -n grad p on the water, -(1 - n) grad p on the soil; docs/physics.md):
// - the water: -grad p / rho_w in the volume form sum_j V_j (p_i + p_j) grad W_ij, V_j of a water
//   particle its mixture volume m / (n rho_w), so that the form holds across the soil's edge;
// - the soil: the pore pressure at the soil particle (the Shepard average of the water and the
//   walls around it, written as its p) and its gradient in the difference form that a uniform
//   pressure leaves at zero, over the grains' density.
// Both add the head gradient's pull on their phase (HEADGRAD). The first force terms of the
// list: they set the acceleration of their phase.
#include "sph/terms/mixture_term.h"

namespace sph::terms {

template <int D>
class WaterPressureForceOf : public MixtureTermOf<D> {
 public:
  explicit WaterPressureForceOf(Vec<D> head) : head_(head) {}
  Stage stage() const override { return Stage::Force; }
  std::string describe() const override { return "water: -grad p / rho_w (2.22, volume form)"; }
  std::string reads() const override { return "m rho p (water, walls)"; }
  std::string writes() const override { return "acc (water)"; }
  void apply(MixtureOf<D>& m) override;

 private:
  Vec<D> head_;
};

template <int D>
class PorePressureForceOf : public MixtureTermOf<D> {
 public:
  PorePressureForceOf(double grain_density, Vec<D> head) : grain_density_(grain_density), head_(head) {}
  Stage stage() const override { return Stage::Force; }
  std::string describe() const override { return "soil: - grad p / rho_s (the pore pressure)"; }
  std::string reads() const override { return "m rho p (water, walls)"; }
  std::string writes() const override { return "p, acc (soil)"; }
  void apply(MixtureOf<D>& m) override;

 private:
  double grain_density_;
  Vec<D> head_;
};

extern template class WaterPressureForceOf<2>;
extern template class WaterPressureForceOf<3>;
extern template class PorePressureForceOf<2>;
extern template class PorePressureForceOf<3>;

}  // namespace sph::terms
