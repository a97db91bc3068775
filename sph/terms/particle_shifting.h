#pragma once
// Fickian particle shifting (Lind et al. 2012, physics/particle_shifting_lind2012.h; SHIFT A):
// after the move, each material particle steps down the gradient of the particle concentration,
// tangentially on the free surface, and (SHIFTV 1, the default) its velocity follows it by a
// Taylor step. Not in the book: an option. Acts in the Placement stage of the projection
// scheme.
#include "sph/physics/particle_shifting_lind2012.h"
#include "sph/terms/projection_term.h"

namespace sph::terms {

template <int D>
class ParticleShiftingOf : public ProjectionTermOf<D> {
 public:
  // w_dx: the kernel's value at one spacing (the anti-clumping term's reference).
  ParticleShiftingOf(double A, double h, double dx, double w_dx, bool correct_velocity)
      : A_(A), h_(h), dx_(dx), w_dx_(w_dx), correct_velocity_(correct_velocity) {}
  std::string describe() const override;
  std::string reads() const override { return "x m rho v free"; }
  std::string writes() const override { return correct_velocity_ ? "x v" : "x"; }
  void apply(ProjectionStage stage, ProjectionStepOf<D>& st) override;

 private:
  double A_, h_, dx_, w_dx_;
  bool correct_velocity_;
  physics::ShiftWork<D> work_;
};

extern template class ParticleShiftingOf<2>;
extern template class ParticleShiftingOf<3>;

}  // namespace sph::terms
