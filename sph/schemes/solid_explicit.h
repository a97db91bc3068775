#pragma once
// The explicit solid scheme of book 2.4 for the elasto-plastic modes (EP = 1, 2, 3), with the
// velocity-Verlet integration of eqs. 2.121-2.124 (kick-drift-kick):
//   v^{n+1/2} = v^n + dt/2 a^n                                     (2.122)
//   x^{n+1}   = x^n + dt v^{n+1/2}                                 (2.121)
//   rho^{n+1} by summation (2.51), normalised summation (2.52) or the rate form (2.55), CONT
//   L^{n+1/2} = sum_j V_j (v_j - v_i) (x) grad W_ij at x^{n+1}      (2.96-2.98, corrected)
//   sigma^{n+1} = Jaumann step of the mode's law over dt            (2.92-2.101)
//   a^{n+1}   = stress divergence (2.59) + Monaghan viscosity (2.60-2.64)
//               + Monaghan (2000) artificial stress (when ASTRESS > 0) + g
//   v^{n+1}   = v^{n+1/2} + dt/2 a^{n+1}                           (2.123)
// The laws are units over the pointwise updates of sph/physics (terms/constitutive_law.h:
// linear_elastic_law, drucker_prager_law, cam_clay_law): chosen once for the run, each updates
// the whole phase in one loop of its own, with no per-particle dispatch. Boundary particles
// follow sph/physics/solid_boundary.h; walls at rest take their stress from the material
// (sph/physics/wall_stress_extrapolation.h). No pressure field and no pressure solve exist here.
// One code for D = 2 (plane strain, the book's) and D = 3 (the full stress tensor, z vertical).
#include <memory>
#include <vector>

#include "sph/kernels/kernels.h"
#include "sph/config/parameters.h"
#include "sph/neighbors/pair_list.h"
#include "sph/neighbors/verlet_list.h"
#include "sph/physics/artificial_viscosity_monaghan.h"
#include "sph/physics/jaumann_rate.h"
#include "sph/physics/kernel_correction.h"
#include "sph/physics/body_force.h"
#include "sph/schemes/scheme.h"
#include "sph/terms/constitutive_law.h"
#include "sph/terms/term.h"

namespace sph::schemes {

template <int D>
class SolidExplicitOf : public SchemeOf<D> {
 public:
  using V = Vec<D>;
  using Particles = ParticleSetOf<D>;
  using Stress = physics::StressOf<D>;
  using Strain = physics::StrainOf<D>;
  // Throws InputError when the material constants do not make a valid law.
  SolidExplicitOf(const Parameters& p, const kernels::Kernel<D>& kernel);
  std::string name() const override { return "explicit solid, velocity Verlet (book 2.4, 2.121-2.124)"; }
  std::vector<std::string> terms() const override;
  void prepare(Particles& s, double time) override;
  StepBound stable_step(const Particles& s) const override;
  void advance(Particles& s, double dt, long step, double time, StepReport& report) override;
  const std::vector<V>& gauge_forces() const override { return gauge_force_; }

  // The elastic P-wave speed sqrt((K + 4G/3) / rho) [m/s] of the largest stiffness present.
  double wave_speed() const { return c_max_; }

 private:
  void build_pairs(const Particles& s);
  void update_density(Particles& s, double dt);
  void update_stress(Particles& s, double dt, StepReport& report);
  void update_wave_speed(const Particles& s);
  void update_correction(const Particles& s);
  void acceleration(Particles& s);

  Parameters p_;
  kernels::Kernel<D> kernel_;
  double h_, dx_;
  V g_;                        // the body force of the current step (body_ at its time)
  physics::BodyForceOf<D> body_;
  std::unique_ptr<terms::ConstitutiveLawOf<D>> law_;   // chosen once (terms/constitutive_law.h)
  physics::MonaghanViscosity av_;   // for the gauges' share of the artificial viscosity
  terms::TermListOf<D> terms_;      // the force terms, in order (terms/solid_terms.cpp)
  physics::RotationScheme rotation_ = physics::RotationScheme::Strang;
  neighbors::VerletListOf<V> verlet_;
  neighbors::PairListOf<V> pairs_;
  std::vector<char> active_, boundary_, corrected_;   // material particles; boundary particles
  std::vector<char> extrapolated_;                    // walls whose stress is extrapolated
  bool extrapolate_ = false;                          // some are
  std::vector<V> v_prescribed_, v_seen_, acc_, xn_;
  std::vector<double> rho_eff_, drho_, c_, rho_sum_;
  std::vector<physics::VelocityGradientOf<D>> L_;
  // stress_divergence corrected: the kernel correction of every particle, computed once a step
  // (update_correction) for the divergence term and the velocity gradient.
  bool corrected_divergence_ = false;
  std::vector<physics::CorrectionMatrix<D>> C_;
  std::vector<V> gauge_force_;
  double c_max_ = 0.0;
  double max_acc_ = 0.0;
};

using SolidExplicit = SolidExplicitOf<2>;
using SolidExplicit3 = SolidExplicitOf<3>;
extern template class SolidExplicitOf<2>;
extern template class SolidExplicitOf<3>;

}  // namespace sph::schemes
