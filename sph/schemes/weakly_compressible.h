#pragma once
// The weakly compressible scheme for water (NNB = 1, SCHEME weakly-compressible), the fluid
// phase of book ch. 6 (6.1.4): the pressure follows the density through the Tait equation of
// state (6.2) instead of a pressure Poisson solve, and the step is explicit, velocity Verlet
// (kick-drift-kick, eqs. 2.121-2.124, as the solid scheme):
//   v^{n+1/2} = v^n + dt/2 a^n
//   x^{n+1}   = x^n + dt v^{n+1/2}
//   rho^{n+1} = rho^n + dt [continuity (2.55) + delta-SPH diffusion (Molteni and Colagrossi
//               2009)] at x^{n+1} with v^{n+1/2}
//   p = Tait(rho^{n+1}) (6.2); the walls' p and rho by Adami et al. (2012)
//   a^{n+1}   = pressure gradient (2.22) + Morris viscosity (2.117-2.120)
//               + Monaghan artificial viscosity (2.60-2.64, when ALPHA > 0) + g
//   v^{n+1}   = v^{n+1/2} + dt/2 a^{n+1}
// The step is bounded by the sound speed c0 (0.4 h / (c0 + |v|), eq. 2.108); the run loop
// sub-steps when the scene's DT is larger. There is no pressure solve and no stress field.
// The scheme is the integrator above; the rates are its list of terms (terms/term.h,
// terms/weakly_compressible_terms.cpp), evaluated stage by stage.
#include <vector>

#include "sph/config/parameters.h"
#include "sph/kernels/kernels.h"
#include "sph/neighbors/pair_list.h"
#include "sph/neighbors/verlet_list.h"
#include "sph/physics/body_force.h"
#include "sph/schemes/scheme.h"
#include "sph/terms/term.h"

namespace sph::schemes {

template <int D>
class WeaklyCompressibleOf : public SchemeOf<D> {
 public:
  using V = Vec<D>;
  using Particles = ParticleSetOf<D>;
  WeaklyCompressibleOf(const Parameters& p, const kernels::Kernel<D>& kernel);
  std::string name() const override {
    return "weakly compressible, Tait (6.2), velocity Verlet (2.121-2.124)";
  }
  std::vector<std::string> terms() const override;
  void prepare(Particles& s, double time) override;
  StepBound stable_step(const Particles& s) const override;
  void advance(Particles& s, double dt, long step, double time, StepReport& report) override;
  // The free-surface flag of MOVE.MGF: a material particle whose Shepard sum is below BETA.
  void prepare_output(Particles& s) override;
  const std::vector<V>& gauge_forces() const override { return gauge_force_; }

  double sound_speed() const { return fluid_.eos.c0; }

 private:
  void build_pairs(const Particles& s);
  // The density rate of the present configuration and velocities: the density-rate terms.
  void density_rate(Particles& s);
  // The state terms (pressure 6.2, the walls' state), then the force terms, then g.
  void accelerations(Particles& s);

  Parameters p_;
  kernels::Kernel<D> kernel_;
  physics::BodyForceOf<D> body_;
  // The water every term reads (its g the body force at the time of the evaluation), and the
  // terms in their order (terms/weakly_compressible_terms.cpp).
  terms::FluidOf<D> fluid_;
  terms::TermListOf<D> terms_;
  neighbors::VerletListOf<V> verlet_;
  neighbors::PairListOf<V> pairs_;
  std::vector<char> active_, wall_;
  std::vector<V> acc_;
  std::vector<double> drho_, c_;   // c_: the signal speed c0 per particle
  std::vector<V> gauge_force_;
  double max_acc_ = 0.0;
};

using WeaklyCompressible = WeaklyCompressibleOf<2>;
using WeaklyCompressible3 = WeaklyCompressibleOf<3>;
extern template class WeaklyCompressibleOf<2>;
extern template class WeaklyCompressibleOf<3>;

}  // namespace sph::schemes
