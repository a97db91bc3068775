#pragma once
// The projection (book 2.3.4, eqs. 2.45-2.50): the pressure Poisson equation with the
// Cleary-Monaghan Laplacian and the source div u* / dt + alpha (rho0 - rho*) / (rho0 dt^2)
// (Asai et al. 2012; PPEDIV, PPEALPHA), or the density error alone (eq. 2.45), solved by ICCG
// or CG with BoomerAMG (PPESOLVER), then the corrected velocity v^{n+1} = u* - dt grad p / rho
// with the symmetric pressure gradient (2.22). Negative pressures are cut to zero (as in MPS,
// Koshizuka and Oka 1996): a free-surface flow carries no tension, and the truncated support
// next to the surface otherwise pulls particles into clumps. The free-surface particles hold
// p = 0 (eq. 2.115) or, with FSDEPTH, the hydrostatic pressure of their depth below the
// surface, rho0 |g| FSDEPTH dx.
#include "sph/config/parameters.h"
#include "sph/physics/pressure_poisson.h"
#include "sph/terms/projection_term.h"

namespace sph::terms {

template <int D>
class PressureProjectionOf : public ProjectionTermOf<D> {
 public:
  using V = Vec<D>;
  explicit PressureProjectionOf(const Parameters& p);
  std::string describe() const override;
  std::string reads() const override { return "m rho u* free"; }
  std::string writes() const override { return "p, v, gauge forces"; }
  void apply(ProjectionStage stage, ProjectionStepOf<D>& st) override;

 private:
  const Parameters& p_;
  // The free-surface particles' depth below the surface [spacings] (FSDEPTH): their pressure
  // is rho0 |g| depth dx, the hydrostatic pressure half a spacing down for the default 0.5 of
  // 3D Bingham soil, instead of the book's 0 (docs/physics-bingham.md).
  const double surface_depth_;
  physics::PressurePoisson poisson_;
  std::vector<double> div_;
  std::vector<V> ap_;
};

extern template class PressureProjectionOf<2>;
extern template class PressureProjectionOf<3>;

}  // namespace sph::terms
