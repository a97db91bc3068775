#pragma once
// The soil-water coupled scheme (NNB = 3, book 6.1.4): water particles (material 1) and soil
// particles (material 2) that may occupy the same positions (6.2.3), each phase with its own
// pair lists (water-water and water-wall, soil-soil and soil-wall, water-soil), exchanging
// the drag of Biot's mixture theory (eqs. 6.6-6.7). Momentum equations of the two phases, per
// unit volume of the mixture (n the porosity, rho_w and rho_s the water's and the grains'
// densities, sigma' the soil's effective stress, p the water pressure):
//   water  n rho_w       dv_w/dt = -n grad p               + n rho_w g       - R
//   soil   (1-n) rho_s   dv_s/dt = div sigma' - (1-n) grad p + (1-n) rho_s g + R
//   R = n^2 rho_w g / k (v_w - v_s)   (eqs. 6.6-6.7, k the permeability [m/s])
// so that the mixture feels -grad p + div sigma' + rho_mix g, a soil at rest under still water
// carries its buoyant weight (1-n)(rho_s - rho_w) g, and water seeping through a soil at rest
// reaches Darcy's flux n (v_w - v_s) = k i. The book writes the drag only; the pressure terms
// are those of the mixture theory it cites (Biot 1941; the SPH form of Bui et al. 2007).
//
// Per particle the water carries its partial density n rho_w (continuity, eq. 2.55 in the
// volume form rho_i sum_j V_j (v_i - v_j) . grad W), and its pressure is the Tait pressure
// (6.2) of the intrinsic density rho / n, with n the local porosity 1 - sum_soil V_j W_ij
// (1 outside the soil, the soil's n inside). The soil is the elastic law of eqs. 6.3-6.5
// (plane strain in 2D, full tensors in 3D) on its partial density (1 - n) rho_s.
//
// Step: leapfrog for both phases (velocity Verlet, 2.121-2.124, with the half kicks of two
// consecutive steps as one; the velocities held are the half-step ones): the kick by all forces
// but the drag, then the drag over the same interval by backward Euler (physics/drag_biot.h),
// then the drift. The kick's forces and the drag balance exactly at a steady seepage, so the
// drift runs at the Darcy flux at any step; one drag solve a step. The
// drag acts between the two phases' Shepard averages at the soil points, so phases moving
// together feel none; its impulses sum to zero (momentum to round-off), and no permeability
// bounds the step: at k -> 0 the phases move together, as they should.
#include <memory>
#include <string>
#include <vector>

#include "sph/config/parameters.h"
#include "sph/kernels/kernels.h"
#include "sph/neighbors/pair_list.h"
#include "sph/neighbors/verlet_list.h"
#include "sph/physics/artificial_viscosity_monaghan.h"
#include "sph/physics/body_force.h"
#include "sph/physics/drag_biot.h"
#include "sph/physics/equation_of_state_tait.h"
#include "sph/physics/jaumann_rate.h"
#include "sph/physics/linear_elastic.h"
#include "sph/physics/stress3.h"
#include "sph/schemes/scheme.h"
#include "sph/terms/constitutive_law.h"
#include "sph/terms/mixture_term.h"

namespace sph::schemes {

template <int D>
class SoilWaterCoupledOf : public SchemeOf<D> {
 public:
  using V = Vec<D>;
  using Particles = ParticleSetOf<D>;
  using Stress = physics::StressOf<D>;
  using Strain = physics::StrainOf<D>;
  SoilWaterCoupledOf(const Parameters& p, const kernels::Kernel<D>& kernel);
  std::string name() const override {
    return "soil-water coupled (6.1.4): Tait water, elastic soil, Biot drag, leapfrog";
  }
  std::vector<std::string> terms() const override;
  void prepare(Particles& s, double time) override;
  StepBound stable_step(const Particles& s) const override;
  void advance(Particles& s, double dt, long step, double time, StepReport& report) override;
  void prepare_output(Particles& s) override;
  // The water's largest compression or expansion |rho / n - rho_w| / rho_w against 5 %, and its
  // largest speed of the run so far against c0 / 10: a weakly compressible water that is
  // sound stays within about 1 % and below c0 / 20.
  Health health(const Particles& s) const override;
  const std::vector<V>& gauge_forces() const override { return gauge_force_; }

  // The drag coefficient n^2 rho_w g / k [kg/(m3 s)].
  double drag_coefficient() const { return drag_; }

 private:
  void build_pairs(const Particles& s);
  // Porosity at the water particles, intrinsic densities, the walls as each phase sees them.
  void phase_views(const Particles& s);
  // The views the terms read (terms/mixture_term.h).
  terms::MixtureOf<D> mixture(Particles& s);
  void update_densities(Particles& s, double dt);
  void update_soil_stress(Particles& s, double dt);
  void accelerations(Particles& s);
  // The skeleton's P-wave speed at the modulus of accumulated shear strain gamma (the step's
  // bound follows the decayed modulus).
  double soil_wave_speed(double gamma) const;
  // The soil layers' own porosities and permeabilities, for the term list ("" when none).
  std::string soil_layers_text() const;
  // The implicit drag over dt; returns the solver's iterations (report); a solve that does
  // not converge stops the run with the step.
  physics::DragSolve apply_drag(Particles& s, double dt, long step, double time);

  Parameters p_;
  kernels::Kernel<D> kernel_;
  double h_;
  V g_;
  physics::BodyForceOf<D> body_;
  physics::TaitEOS eos_;
  physics::ElasticModuli elastic_;
  std::unique_ptr<terms::ConstitutiveLawOf<D>> law_;   // the skeleton's
  physics::MonaghanViscosity av_soil_, av_water_;
  double drag_ = 0.0;           // n^2 rho_w g / k
  V head_water_, head_soil_;    // the head gradient's pull per unit mass of each phase
  neighbors::PeriodicX period_;
  double gamma_ref_ = 0.0;      // modulus decay (0: none)
  double c_soil_ = 0.0;         // P-wave speed of the skeleton at its initial modulus [m/s]
  double n_min_ = 0.0, n_max_ = 0.0;   // the soil's least and largest porosity (layers)
  double max_acc_ = 0.0;
  // The fastest water particle of the run so far (health()).
  struct Fastest {
    double speed = 0.0;
    int id = 0;
    double time = 0.0;
    V x{};
  } fastest_water_;
  bool half_kick_ = true;       // the first step from t = 0 kicks by dt / 2 (leapfrog's start)
  double last_dt_ = 0.0;        // the last step's dt: a kick spans half of it and half of this
  double time_ = 0.0;           // the time of the state (the last step's end)
  double m_soil_wall_ = 0.0, rho_soil_wall_ = 0.0;   // the walls as the soil sees them
  neighbors::VerletListOf<V> verlet_;
  neighbors::PairListOf<V> water_, soil_, cross_;
  // Pair (i, j) by the phases (0 wall, 1 water, 2 soil): list 0 water_, 1 soil_, 2 cross_.
  neighbors::PairSplit split_{&phase_, 3, {-1, 0, 1, 0, 0, 2, 1, 2, 1}};
  std::vector<char> phase_;     // 0 wall, 1 water, 2 soil
  std::vector<char> water_mask_, soil_mask_, wall_mask_, not_soil_;
  std::vector<double> nloc_;    // porosity at water particles (1 elsewhere)
  std::vector<double> rho_w_;   // water view: intrinsic density of water, the walls' Tait density
  std::vector<double> m_s_, rho_s_;   // soil view: masses and partial densities (walls soil-like)
  std::vector<double> c_, drho_, volume_, inverse_mass_;
  std::vector<double> soil_scale_;   // soil layers: (n_p / n)^2 k / k_p at the soil particles
  std::vector<double> drag_scale_;   // soil layers: the drag factor at each point
  bool has_water_ = false;      // any water particle (else the soil's walls take its dry weight)
  std::vector<V> v_prescribed_, v_seen_, acc_;
  std::vector<physics::VelocityGradientOf<D>> L_;
  std::vector<V> gauge_force_;
  physics::BiotDragWork<V> drag_work_;
  terms::MixtureTermListOf<D> terms_;
};

using SoilWaterCoupled = SoilWaterCoupledOf<2>;
using SoilWaterCoupled3 = SoilWaterCoupledOf<3>;

extern template class SoilWaterCoupledOf<2>;
extern template class SoilWaterCoupledOf<3>;

}  // namespace sph::schemes
