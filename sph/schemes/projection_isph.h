#pragma once
// The projection scheme of book 2.3.4 for the hydrodynamic modes (NNB = 1, 2):
//   predictor   u* = u^n + dt (div(mu grad u)/rho + g)            (eq. 2.31 without grad p)
//               x* = x^n + dt u*
//   density     rho* by summation at x* (eq. 2.51); with the divergence source (the default)
//               the pressure is solved at x^n instead and rho* = rho^n
//   free surface rho* < beta rho0 -> p = 0                        (eq. 2.115)
//   pressure    div(grad p / rho) = (rho* - rho0) / (rho0 dt^2)... (eqs. 2.45-2.50), ICCG
//   corrector   u^{n+1} = u* - dt grad p / rho                     (eq. 2.32)
//               x^{n+1} = x^n + dt (u^n + u^{n+1}) / 2  (XSPH-smoothed when chi > 0, 2.116)
// The pressure solved for is the full pressure p^{n+1} rather than the increment P' of 2.45;
// the two are equivalent when the predictor carries no pressure gradient, and the full
// pressure needs no accumulated state. Walls are pseudo-boundary particles with the no-slip
// condition of Morris et al. (1997), eqs. 2.117-2.120.
//
// The viscosity per particle comes from a ViscosityLaw: constant for water (NNB = 1), the
// Bingham equivalent viscosity for soil (NNB = 2). When the explicit viscous limit
// 0.125 h^2 / nu of eq. 2.108 is below the step, the viscous term is taken implicitly.
#include <functional>
#include <memory>
#include <vector>

#include "sph/kernels/kernels.h"
#include "sph/config/parameters.h"
#include "sph/neighbors/pair_list.h"
#include "sph/neighbors/verlet_list.h"
#include "sph/physics/viscosity_law.h"
#include "sph/physics/body_force.h"
#include "sph/schemes/scheme.h"
#include "sph/terms/projection_term.h"

namespace sph::schemes {

using physics::ViscosityLaw;
using physics::ViscosityLawOf;

// The integrator of the projection scheme: one step in the stages of terms/projection_term.h,
// each stage running the scheme's term list (terms/projection_terms.h). The integrator itself
// owns the configurations: the density summation (2.51) at x^n, the intermediate
// configuration x* = x^n + dt u* whose density the density-invariant source needs, the move
// x^{n+1} = x^n + dt (v^n + v_move) / 2, and the step bound.
template <int D>
class ProjectionISPHOf : public SchemeOf<D> {
 public:
  using V = Vec<D>;
  using Particles = ParticleSetOf<D>;
  ProjectionISPHOf(const Parameters& p, const kernels::Kernel<D>& kernel, ViscosityLawOf<D> law,
                   std::string law_name);
  std::string name() const override { return "projection ISPH (book 2.3.4)"; }
  std::vector<std::string> terms() const override;
  void prepare(Particles& s, double time) override;
  StepBound stable_step(const Particles& s) const override;
  void advance(Particles& s, double dt, long step, double time, StepReport& report) override;
  const std::vector<V>& gauge_forces() const override { return gauge_force_; }
  // Warns when a step unflagged most of the free surface at once (below).
  Health health(const Particles& s) const override;

 private:
  Parameters p_;
  kernels::Kernel<D> kernel_;
  V g_;                        // the body force of the current step (body_ at its time)
  physics::BodyForceOf<D> body_;
  // The pairs and the summation density (2.51) at configuration s.x, into rho.
  void summation_at(const Particles& s, std::vector<double>& rho);

  neighbors::VerletListOf<V> verlet_;
  neighbors::PairListOf<V> pairs_;
  std::vector<char> wall_;         // one flag per particle
  bool walls_fixed_ = false;       // no wall particle moves: walls far from the material idle
  std::vector<double> wall_rho_;   // each wall's summation over its wall partners alone
  terms::ProjectionTermListOf<D> terms_;
  std::vector<double> rho_n_, rho_star_, rho_eff_;
  std::vector<V> ustar_, xn_, vnew_;
  std::vector<V> gauge_force_;
  double max_acc_ = 0.0;
  // The free surface's collapse: the largest share of the flagged material particles that
  // one step unflagged (of at least kCollapseMinFlags), and that step. A surface row pressed
  // past rho0 together loses its Dirichlet rows at once, and the solve then throws it
  // (docs/validation.md, "Larger steps on water at rest").
  std::vector<char> free_before_;
  struct Collapse {
    double share = 0.0;
    int lost = 0, of = 0;
    long step = -1;
    double time = 0.0;
  } collapse_;
  void record_collapse(const Particles& s, long step, double time);
};
using ProjectionISPH = ProjectionISPHOf<2>;
using ProjectionISPH3 = ProjectionISPHOf<3>;
extern template class ProjectionISPHOf<2>;
extern template class ProjectionISPHOf<3>;

// Constant dynamic viscosity eta of 2.dat for every particle (NNB = 1).
template <int D = 2>
ViscosityLawOf<D> newtonian_viscosity(double eta);

}  // namespace sph::schemes
