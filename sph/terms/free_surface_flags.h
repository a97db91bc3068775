#pragma once
// The free-surface particles of the projection scheme: where the pressure equation takes its
// Dirichlet condition p = 0. By density (book eq. 2.115: rho < beta rho0, FSBETA) and, where
// FSDIVR > 0 (1.5 by default in 2D, for water and Bingham soil), also by the divergence of the position (Lee
// et al. 2008, physics/free_surface.h) where the particle is not compressed, and where FSALONE
// > 0 (0.5 by default in 2D, for water) a particle alone at a wall whatever its density. They
// act in the FreeSurface stage, on the solve's configuration.
#include "sph/terms/projection_term.h"

namespace sph::terms {

template <int D>
class FreeSurfaceByDensityOf : public ProjectionTermOf<D> {
 public:
  FreeSurfaceByDensityOf(double rho0, double beta) : rho0_(rho0), beta_(beta) {}
  std::string describe() const override;
  std::string reads() const override { return "rho"; }
  std::string writes() const override { return "free"; }
  void apply(ProjectionStage stage, ProjectionStepOf<D>& st) override;

 private:
  double rho0_, beta_;
};

template <int D>
class FreeSurfaceByDivergenceOf : public ProjectionTermOf<D> {
 public:
  // limit: FSDIVR (0: off); alone: FSALONE (0: off).
  FreeSurfaceByDivergenceOf(double rho0, double limit, double alone)
      : rho0_(rho0), limit_(limit), alone_(alone) {}
  std::string describe() const override;
  std::string reads() const override { return "x m rho"; }
  std::string writes() const override { return "free"; }
  void apply(ProjectionStage stage, ProjectionStepOf<D>& st) override;

 private:
  double rho0_, limit_, alone_;
};

extern template class FreeSurfaceByDensityOf<2>;
extern template class FreeSurfaceByDensityOf<3>;
extern template class FreeSurfaceByDivergenceOf<2>;
extern template class FreeSurfaceByDivergenceOf<3>;

}  // namespace sph::terms
