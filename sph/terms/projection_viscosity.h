#pragma once
// The viscous term of the projection scheme (book eq. 2.29, Morris et al. 1997, with the
// no-slip walls of eqs. 2.117-2.120), for a viscosity law (Newtonian, or the Bingham law of
// eq. 2.60 evaluated each step). Explicit while dt is within the viscous limit 0.125 h^2 / nu
// (eq. 2.108); past it implicit (backward Euler), in one of two places (VSPLIT):
// - after (default): the predictor carries the body force alone, the pressure is solved for
//   it, and the implicit viscous step over the whole dt acts on the corrected velocity, so that
//   a stiff (yielding) viscosity resists the whole of the step's net force, body force and
//   pressure gradient together. A frictional heap below its friction angle then comes to rest.
// - strang: V(dt/2) P(dt) V(dt/2), each half with half the body force (the split before
//   2026-12-25). The second half acts on a velocity the projection has balanced, plus half a
//   step of unbalanced g; the strain rate that leaves keeps the viscosity off its cap, and a
//   heap below its friction angle creeps without end (docs/physics-bingham.md).
// With Coulomb walls (NNB = 2, WALLFRIC > 0) the wall pairs carry no viscosity: the walls act by
// their pressure and by a friction drag, tangential force at most tan(delta) times the normal
// one, taken in the implicit step after the projection.
#include "sph/config/parameters.h"
#include "sph/physics/viscosity_implicit.h"
#include "sph/physics/viscosity_law.h"
#include "sph/physics/wall_friction_coulomb.h"
#include "sph/terms/projection_term.h"

namespace sph::terms {

template <int D>
class ProjectionViscosityOf : public ProjectionTermOf<D> {
 public:
  using V = Vec<D>;
  ProjectionViscosityOf(const Parameters& p, physics::ViscosityLawOf<D> law, std::string law_name);
  std::string describe() const override;
  std::string reads() const override { return "m rho v p"; }
  std::string writes() const override { return "u*, v, gauge forces"; }
  void apply(ProjectionStage stage, ProjectionStepOf<D>& st) override;

 private:
  // The viscous term is implicit when dt exceeds this (eq. 2.108's 0.125 h^2 / nu).
  double explicit_viscous_limit() const;
  physics::ViscosityInputOf<D> input(ProjectionStepOf<D>& st, physics::WallDragOf<D>* drag) const;
  void predictor(ProjectionStepOf<D>& st);
  // The implicit step after the pressure correction: over dt (after) or its second half (strang).
  void after_projection(ProjectionStepOf<D>& st);
  // Adds to the gauges the viscous force of the implicit velocities u (the step's after the
  // solve, or the first half's with the Strang split).
  void add_gauge_viscous_force(const physics::ViscosityInputOf<D>& vin, std::vector<V>& u,
                               ProjectionStepOf<D>& st);

  const Parameters& p_;
  physics::ViscosityLawOf<D> law_;
  std::string law_name_;
  double tan_delta_ = 0.0;   // Coulomb walls
  bool after_ = true;        // VSPLIT after: the whole implicit step after the projection
  std::vector<double> mu_;
  std::vector<V> acc_;
  double max_mu_ = 0.0;
  bool implicit_used_ = false;
  physics::WallDragOf<D> drag_;
  physics::ImplicitViscousSolver<D> solver_;
};

extern template class ProjectionViscosityOf<2>;
extern template class ProjectionViscosityOf<3>;

}  // namespace sph::terms
