#pragma once
// The wall guard (physics/wall_penetration_guard.h): a material particle closer than a quarter
// spacing to a wall line is put back and loses its velocity into the wall; the run reports the
// count. Always on in the projection scheme, in its Placement stage (last).
#include "sph/terms/projection_term.h"

namespace sph::terms {

template <int D>
class WallGuardOf : public ProjectionTermOf<D> {
 public:
  explicit WallGuardOf(double dx) : dx_(dx) {}
  std::string describe() const override { return "wall guard: particles kept 0.25 dx in front of every wall line"; }
  std::string reads() const override { return "x normal"; }
  std::string writes() const override { return "x, v"; }
  void apply(ProjectionStage stage, ProjectionStepOf<D>& st) override;

 private:
  double dx_;
};

extern template class WallGuardOf<2>;
extern template class WallGuardOf<3>;

}  // namespace sph::terms
