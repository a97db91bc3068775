#pragma once
// XSPH (Monaghan 1992, book eq. 2.116; XSPH chi): the particles move with the velocity
// smoothed over their material neighbours, the momentum equation keeps v^{n+1}. Acts in the
// Motion stage of the projection scheme.
#include "sph/terms/projection_term.h"

namespace sph::terms {

template <int D>
class XsphOf : public ProjectionTermOf<D> {
 public:
  explicit XsphOf(double chi) : chi_(chi) {}
  std::string describe() const override;
  std::string reads() const override { return "m rho v"; }
  std::string writes() const override { return "the velocity that moves x"; }
  void apply(ProjectionStage stage, ProjectionStepOf<D>& st) override;

 private:
  double chi_;
  std::vector<Vec<D>> vhat_;
};

extern template class XsphOf<2>;
extern template class XsphOf<3>;

}  // namespace sph::terms
