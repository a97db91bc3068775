#include "sph/schemes/soil_water_coupled.h"

#include <algorithm>
#include <cstring>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "sph/core/error.h"
#include "sph/neighbors/parallel_threshold.h"
#include "sph/physics/drag_biot.h"
#include "sph/physics/mixture_porosity.h"
#include "sph/physics/excess_pore_pressure.h"
#include "sph/physics/solid_boundary.h"
#include "sph/physics/stress_fields.h"
#include "sph/physics/velocity_gradient.h"
#include "sph/schemes/time_step_bound.h"
#include "sph/terms/soil_water_terms.h"

namespace sph::schemes {

namespace {
constexpr char kWall = terms::kWallPhase, kWater = terms::kWaterPhase, kSoil = terms::kSoilPhase;
}  // namespace

template <int D>
SoilWaterCoupledOf<D>::SoilWaterCoupledOf(const Parameters& p, const kernels::Kernel<D>& kernel)
    : p_(p),
      kernel_(kernel),
      h_(p.smoothing_length),
      g_(p.gravity<D>()),
      body_(p),
      verlet_(kernels::support_of(kernel), 0.5 * p.spacing) {
  if (p.mode != Mode::SoilWater) throw std::logic_error("soil-water scheme needs NNB = 3");
  if (!p.gauges.empty())
    throw InputError({"2.dat", 0, "GAUGE"},
                     "force gauges are not measured in the soil-water mode yet; remove them");
  eos_ = {p.density, p.sound_speed, p.tait_gamma};
  elastic_ = physics::elastic_moduli(p.young, p.poisson);
  // The skeleton's law (terms/decaying_elastic_law.h): elastic with the modulus decay, and
  // Drucker-Prager on the effective stress as an option.
  try {
    law_ = terms::make_constitutive_law<D>(p);
  } catch (const std::invalid_argument& e) {
    throw InputError({"2.dat", 0, "PHI"}, e.what());
  }
  av_soil_ = {p.av_alpha, p.av_beta, p.av_eps, h_};
  av_water_ = {p.artificial_viscosity, 0.0, 0.01, h_};
  // The drag takes g as the unit of the hydraulic conductivity k: the scene's gravity, or
  // 9.81 m/s2 in a scene without it.
  const double gk = norm(p.gravity<D>()) > 0 ? norm(p.gravity<D>()) : 9.81;
  drag_ = p.porosity * p.porosity * p.density * gk / p.permeability;
  // The head gradient i as the pore-pressure gradient grad p = -rho_w g i e_x: -n grad p on
  // the water and -(1 - n) grad p on the soil, per unit volume of the mixture.
  head_water_[0] = gk * p.head_gradient;
  head_soil_[0] = gk * p.head_gradient * p.density / p.soil_density;
  if (p.periodic_x1 > p.periodic_x0) {
    period_ = {p.periodic_x0, p.periodic_x1 - p.periodic_x0};
    verlet_.set_periodic(period_);
  }
  gamma_ref_ = p.shear_strain_reference;
  rho_soil_wall_ = (1 - p.porosity) * p.soil_density;
  // Soil layers: the step's bound takes the lightest skeleton (the largest porosity).
  n_min_ = n_max_ = p.porosity;
  for (const Parameters::SoilMaterial& e : p.soil_materials) {
    n_min_ = std::min(n_min_, e.porosity);
    n_max_ = std::max(n_max_, e.porosity);
  }
  c_soil_ = std::sqrt((elastic_.K + 4.0 * elastic_.G / 3.0) / ((1 - n_max_) * p.soil_density));
  terms_ = terms::soil_water_terms<D>(
      p_, terms::SoilWaterMaterialOf<D>{eos_, av_soil_, av_water_, head_water_, head_soil_, rho_soil_wall_});
}

template <int D>
std::vector<std::string> SoilWaterCoupledOf<D>::terms() const {
  std::vector<std::string> t = {
      "phases: water (material 1) and soil (material 2), overlapping; pair lists water-water, "
      "soil-soil, water-soil"};
  for (const auto& term : terms_) t.push_back(terms::term_line(*term));
  t.push_back(law_->describe());
  t.push_back("walls present the soil a velocity mirrored about the prescribed one in each fixed "
              "direction (Adami et al. 2012), the soil's average in each free one");
  t.push_back("drag R = n^2 rho_w g / k (v_w - v_s) (6.6-6.7), n " + term_number(p_.porosity) +
              ", k " + term_number(p_.permeability) + " m/s" + soil_layers_text() +
              " between both phases' Shepard averages at every particle: backward Euler after "
              "each kick (conjugate gradients), momentum to round-off");
  t.push_back("leapfrog (2.121-2.124 with the half kicks of consecutive steps as one): kick, "
              "drag, drift");
  if (p_.head_gradient != 0)
    t.push_back("head gradient i " + term_number(p_.head_gradient) +
                " along x: the pore-pressure gradient -rho_w g i on both phases");
  if (period_.on())
    t.push_back("periodic along x over [" + term_number(period_.x0) + ", " +
                term_number(period_.x0 + period_.length) + ") m (nearest images)");
  if (body_.varies()) t.push_back(body_.describe());
  return t;
}

template <int D>
void SoilWaterCoupledOf<D>::build_pairs(const Particles& s) {
  verlet_.update(s.x, &wall_mask_);
  // Each pair evaluated once, into the list of its two phases: a phase with itself and the
  // walls (water_, soil_), the two phases (cross_); wall-wall pairs are not candidates.
  neighbors::PairListOf<V>* lists[3] = {&water_, &soil_, &cross_};
  neighbors::build_pairs(s.x, verlet_.candidates(), kernel_, split_, lists, 3, period_);
}

template <int D>
void SoilWaterCoupledOf<D>::phase_views(const Particles& s) {
  const int n = s.size();
  nloc_.assign(n, 1.0);
  rho_w_.resize(n);
  m_s_.resize(n);
  rho_s_.resize(n);
  for (int i = 0; i < n; ++i) {
    if (phase_[i] == kWater) {
      double support = 0.0, weighted = 0.0, walls = 0.0;
      for (int k = cross_.offset[i]; k < cross_.offset[i + 1]; ++k) {
        const int j = cross_.j[k];
        const double Vj = s.m[j] / std::max(s.rho[j], 1e-3 * rho_soil_wall_);
        const double nj = std::clamp(1.0 - s.rho[j] / p_.soil_density, 0.0, 1.0);
        support += Vj * cross_.W[k];
        weighted += Vj * nj * cross_.W[k];
      }
      // The walls' share of the support (their lattice volume m / rho0).
      for (int k = water_.offset[i]; k < water_.offset[i + 1]; ++k) {
        const int j = water_.j[k];
        if (phase_[j] == kWall) walls += s.m[j] / p_.density * water_.W[k];
      }
      nloc_[i] = std::max(physics::mixture_porosity(support, weighted, walls), 0.5 * n_min_);
      rho_w_[i] = s.rho[i] / nloc_[i];
    } else if (phase_[i] == kWall) {
      rho_w_[i] = std::max(s.rho[i], 1e-3 * p_.density);
    } else {
      rho_w_[i] = p_.density;
    }
    if (phase_[i] == kWall) {
      m_s_[i] = m_soil_wall_;
      rho_s_[i] = rho_soil_wall_;
    } else {
      m_s_[i] = s.m[i];
      rho_s_[i] = std::max(s.rho[i], 1e-3 * rho_soil_wall_);
    }
  }
}

template <int D>
void SoilWaterCoupledOf<D>::prepare(Particles& s, double time) {
  g_ = body_.at(time);
  time_ = time;
  drag_work_.stencils_valid = false;
  if (!s.has_pressure() || !s.has_stress())
    throw std::logic_error("soil-water scheme needs the pressure and the stress fields");
  const int n = s.size();
  phase_.assign(n, kWall);
  water_mask_.assign(n, 0);
  soil_mask_.assign(n, 0);
  wall_mask_.assign(n, 0);
  int walls = 0;
  double wall_mass = 0.0;
  has_water_ = false;
  for (int i = 0; i < n; ++i) {
    if (period_.on() && (s.x[i].x < period_.x0 || s.x[i].x >= period_.x0 + period_.length)) {
      std::ostringstream os;
      os << "particle " << s.id[i] << " at x = " << s.x[i].x << " m lies outside the periodic range ["
         << period_.x0 << ", " << period_.x0 + period_.length << ") (PERX0, PERX1)";
      throw InputError({"1.dat", 0, "x"}, os.str());
    }
    if (s.is_boundary(i)) {
      wall_mask_[i] = 1;
      ++walls;
      wall_mass = s.m[i];
      continue;
    }
    if (s.pmat[i] == 1) phase_[i] = kWater, water_mask_[i] = 1, has_water_ = true;
    else if (s.pmat[i] >= 2) phase_[i] = kSoil, soil_mask_[i] = 1;
    else
      throw InputError({"1.dat", 0, "pmat"},
                       "particle " + std::to_string(s.id[i]) + " has material " +
                           std::to_string(s.pmat[i]) +
                           ": the soil-water mode has 1 (water) and 2, 3, ... (soil)");
  }
  not_soil_.resize(n);
  for (int i = 0; i < n; ++i) not_soil_[i] = !soil_mask_[i];
  // A wall particle weighs a water particle of the lattice (fc); the soil sees it as one of
  // its own, of the skeleton's lattice mass and partial density.
  m_soil_wall_ = walls ? wall_mass * rho_soil_wall_ / p_.density : 0.0;
  if (eos_.c0 <= 0) eos_.c0 = physics::reference_sound_speed(s, g_);
  c_.assign(n, 0.0);
  // The soil's artificial viscosity keeps the wave speed of the initial modulus. With the
  // decayed one it all but vanishes: the block of 6.2.3 then reached the far wall in 1 s with
  // its soil ahead of the water (measured), where the book's test flows for 3 s with the
  // water ahead.
  for (int i = 0; i < n; ++i) c_[i] = phase_[i] == kSoil ? c_soil_ : eos_.c0;
  // Soil layers: each layer's skeleton at its own partial density, and its drag factor
  // (n_p / n)^2 k / k_p (apply_drag).
  soil_scale_.clear();
  if (!p_.soil_materials.empty()) {
    soil_scale_.assign(n, 1.0);
    for (int i = 0; i < n; ++i) {
      if (phase_[i] != kSoil) continue;
      const double np = p_.porosity_of(s.pmat[i]), r = np / p_.porosity;
      c_[i] *= std::sqrt((1 - n_max_) / (1 - np));
      soil_scale_[i] = r * r * p_.permeability / p_.permeability_of(s.pmat[i]);
    }
  }
  v_prescribed_ = s.v;
  verlet_.invalidate();
  build_pairs(s);
  phase_views(s);
  physics::boundary_presented_velocity(s, soil_, rho_s_, s.v, v_prescribed_, v_seen_, true);
  accelerations(s);
  // A fresh start holds v at t = 0 and kicks half a step first; a restart holds the half-step
  // velocity and continues with the acceleration the unbroken run had (see SolidExplicit).
  half_kick_ = true;
  last_dt_ = 0.0;   // a restart takes the last step as long as its first
  if (static_cast<int>(s.a.size()) == n) {
    half_kick_ = false;
    for (int i = 0; i < n; ++i)
      if (!wall_mask_[i]) acc_[i] = s.a[i];
  }
}

template <int D>
std::string SoilWaterCoupledOf<D>::soil_layers_text() const {
  std::string t;
  for (const Parameters::SoilMaterial& e : p_.soil_materials)
    t += (t.empty() ? " (material " : ", material ") + std::to_string(e.material) + ": n " +
         term_number(e.porosity) + ", k " + term_number(e.permeability) + " m/s";
  return t.empty() ? t : t + ")";
}

template <int D>
double SoilWaterCoupledOf<D>::soil_wave_speed(double gamma) const {
  return gamma_ref_ > 0 ? c_soil_ / std::sqrt(1.0 + gamma / gamma_ref_) : c_soil_;
}

template <int D>
StepBound SoilWaterCoupledOf<D>::stable_step(const Particles& s) const {
  double vmax = 0.0;
  // The skeleton's wave speed at its stiffest particle: with the modulus decay the increment's
  // modulus is E / (1 + gamma / gamma_r), so the least strained soil particle bounds the step
  // (the full modulus until every soil particle has strained).
  double gamma_min = std::numeric_limits<double>::infinity();
  for (int i = 0; i < s.size(); ++i) {
    if (s.is_boundary(i)) continue;
    vmax = std::max(vmax, norm(s.v[i]));
    if (phase_[i] == kSoil) gamma_min = std::min(gamma_min, s.stress.plastic_strain[i]);
  }
  const double c_soil = std::isfinite(gamma_min) ? soil_wave_speed(gamma_min) : c_soil_;
  BoundInput in;
  in.h = h_;
  in.signal_speed = std::max(eos_.c0, c_soil) + vmax;
  in.acceleration = std::max(body_.largest(), max_acc_);
  in.explicit_viscosity = false;
  StepBound b = time_step_bound(in);
  if (std::strncmp(b.limit, "CFL", 3) == 0)
    b.limit = c_soil > eos_.c0 ? (c_soil < c_soil_ ? "soil elastic wave CFL 0.4 h/(c + |v|), decayed modulus"
                                                   : "soil elastic wave CFL 0.4 h/(c + |v|)")
                                : "water sound speed CFL 0.4 h/(c0 + |v|)";
  return b;
}

template <int D>
terms::MixtureOf<D> SoilWaterCoupledOf<D>::mixture(Particles& s) {
  return {s,     water_, soil_, cross_, phase_, water_mask_, soil_mask_, wall_mask_, nloc_, rho_w_,
          m_s_,  rho_s_, v_seen_, c_,   drho_,  acc_,        g_,         has_water_};
}

template <int D>
void SoilWaterCoupledOf<D>::update_densities(Particles& s, double dt) {
  const int n = s.size();
  drho_.assign(n, 0.0);
  terms::MixtureOf<D> mx = mixture(s);
  terms::apply_stage(terms_, terms::Stage::DensityRate, mx);
  for (int i = 0; i < n; ++i)
    if (phase_[i] != kWall) s.rho[i] += dt * drho_[i];
}

template <int D>
void SoilWaterCoupledOf<D>::update_soil_stress(Particles& s, double dt) {
  physics::velocity_gradient(soil_, m_s_, rho_s_, v_seen_, wall_mask_, L_);
  law_->update(s.stress, L_, not_soil_, dt, physics::RotationScheme::Strang);
}

template <int D>
void SoilWaterCoupledOf<D>::accelerations(Particles& s) {
  const int n = s.size();
  terms::MixtureOf<D> mx = mixture(s);
  terms::apply_stage(terms_, terms::Stage::State, mx);
  acc_.assign(n, V{});
  terms::apply_stage(terms_, terms::Stage::Force, mx);
  double amax = 0.0;
  for (int i = 0; i < n; ++i) {
    if (phase_[i] == kWall) continue;
    amax = std::max(amax, norm(acc_[i]));
    acc_[i] += g_;
  }
  max_acc_ = amax;
}

template <int D>
physics::DragSolve SoilWaterCoupledOf<D>::apply_drag(Particles& s, double dt, long step,
                                                     double time) {
  const int n = s.size();
  volume_.resize(n);
  inverse_mass_.resize(n);
  for (int i = 0; i < n; ++i) {
    volume_[i] = phase_[i] == kSoil ? s.m[i] / rho_s_[i] : s.m[i] / std::max(s.rho[i], 1e-300);
    inverse_mass_[i] = 1.0 / s.m[i];
  }
  // The relative velocity's relaxation rate, C (1 / (n rho_w) + 1 / ((1 - n) rho_s)).
  const double lambda = drag_ * (1.0 / (p_.porosity * p_.density) + 1.0 / rho_soil_wall_);
  // Soil layers: the coefficient at each point is C (n_p / n)^2 k / k_p, n_p and k_p the soil
  // particle's material's; at a water point the Shepard average of its soil neighbours' factors
  // (their resistances averaged: the harmonic mean of k).
  const std::vector<double>* scale = nullptr;
  if (!p_.soil_materials.empty()) {
    drag_scale_ = soil_scale_;   // the soil points' own (prepare), the water's below
    for (int i = 0; i < n; ++i) {
      if (phase_[i] != kWater) continue;
      double sw = 0.0, ss = 0.0;
      for (int k = cross_.offset[i]; k < cross_.offset[i + 1]; ++k) {
        const int j = cross_.j[k];
        sw += volume_[j] * cross_.W[k];
        ss += volume_[j] * cross_.W[k] * drag_scale_[j];
      }
      if (sw > 0) drag_scale_[i] = ss / sw;
    }
    scale = &drag_scale_;
  }
  try {
    return physics::apply_biot_drag(cross_, water_, soil_, phase_, inverse_mass_, volume_, drag_,
                                    lambda * dt, dt, s.v, drag_work_, scale);
  } catch (const std::runtime_error& e) {
    throw NumericalError(step, time + dt, -1, e.what());
  }
}

template <int D>
void SoilWaterCoupledOf<D>::advance(Particles& s, double dt, long step, double time,
                                    StepReport& report) {
  const int n = s.size();
  if (static_cast<int>(acc_.size()) != n) throw std::logic_error("soil-water scheme: prepare first");
  g_ = body_.at(time + dt);
  time_ = time + dt;
  // Leapfrog: the kick by all forces but the drag, then the drag over the same interval, then
  // the drift with the velocity that both give (book 2.121-2.124 with the two half kicks of
  // consecutive steps as one). One drag solve a step, and the drift runs at the Darcy velocity
  // of a steady seepage exactly: v = (v + a dt) / (1 + lambda dt) has the fixed point a /
  // lambda. The kick spans from the middle of the last step to the middle of this one, so a
  // step that changes (sub-steps) kicks by the mean of the two.
  const double kick = half_kick_ ? 0.5 * dt : 0.5 * (last_dt_ > 0 ? last_dt_ + dt : 2 * dt);
  half_kick_ = false;
  last_dt_ = dt;
  for (int i = 0; i < n; ++i)
    if (phase_[i] != kWall) s.v[i] += acc_[i] * kick;
  const physics::DragSolve drag = apply_drag(s, kick, step, time);
  report.solver_iterations = drag.iterations;
  report.solver_residual = drag.residual;
  drag_work_.stencils_valid = false;   // the particles move: the next solve makes its own
  for (int i = 0; i < n; ++i) {
    if (phase_[i] != kWall) {
      s.x[i] += s.v[i] * dt;
    } else {
      s.x[i] += v_prescribed_[i] * dt;
    }
    if (period_.on()) s.x[i].x = period_.wrap(s.x[i].x);
  }
  build_pairs(s);
  phase_views(s);
  physics::boundary_presented_velocity(s, soil_, rho_s_, s.v, v_prescribed_, v_seen_, true);
  update_densities(s, dt);
  phase_views(s);   // the intrinsic densities of the new partial densities
  update_soil_stress(s, dt);
  accelerations(s);
  for (int i = 0; i < n; ++i) {
    if (phase_[i] == kWall) continue;
    if (!(std::isfinite(s.rho[i]) && finite(s.v[i]) && finite(acc_[i])))
      throw NumericalError(step, time + dt, s.id[i],
                           "non-finite density, velocity or acceleration in the soil-water scheme");
    if (phase_[i] == kWater && norm(s.v[i]) > fastest_water_.speed) {
      fastest_water_ = {norm(s.v[i]), s.id[i], time + dt, s.x[i]};
    }
    if (phase_[i] == kWater && norm(s.v[i]) > 0.5 * eos_.c0) {
      std::ostringstream os;
      os << "water speed " << norm(s.v[i]) << " m/s is more than half the sound speed c0 = "
         << eos_.c0 << " m/s (set sound_speed to at least 10 times the largest speed)";
      throw NumericalError(step, time + dt, s.id[i], os.str());
    }
    if (phase_[i] == kWater && (rho_w_[i] <= 0.5 * p_.density || rho_w_[i] >= 1.5 * p_.density)) {
      std::ostringstream os;
      os << "water density " << rho_w_[i] << " kg/m3 (intrinsic, rho / n) is more than 50 % off rho_w = "
         << p_.density << " kg/m3: the flow is faster than the sound speed c0 = " << eos_.c0
         << " m/s allows";
      throw NumericalError(step, time + dt, s.id[i], os.str());
    }
  }
  s.a.assign(acc_.begin(), acc_.end());
}

template <int D>
void SoilWaterCoupledOf<D>::prepare_output(Particles& s) {
  // The free-surface flag of the water: a Shepard sum of its phase below BETA.
  const int n = s.size();
  for (int i = 0; i < n; ++i) {
    s.free_surface[i] = 0;
    if (phase_[i] != kWater) continue;
    double sum = water_.W0 * s.m[i] / s.rho[i];
    for (int k = water_.offset[i]; k < water_.offset[i + 1]; ++k) {
      const int j = water_.j[k];
      sum += water_.W[k] * s.m[j] / (phase_[j] == kWall ? rho_w_[j] : s.rho[j]);
    }
    s.free_surface[i] = sum < p_.free_surface_beta;
  }
  // The excess pore pressure under the water's free surface, hydrostatic along the frame's
  // gravity (turned by the tilt; the shaking table's acceleration is not static).
  if (s.pex.size() == static_cast<std::size_t>(n)) {
    V gravity = g_;
    gravity[0] += body_.base_acceleration(time_);
    physics::excess_pore_pressure<D>(s.x, s.p, water_mask_, wall_mask_, gravity, p_.density,
                                     p_.spacing, s.pex);
  }
}

template <int D>
Health SoilWaterCoupledOf<D>::health(const Particles& s) const {
  constexpr double kWarnDeviation = 0.05, kWarnMach = 0.1;
  double worst = 0.0;
  int at = -1;
  for (int i = 0; i < s.size(); ++i) {
    if (phase_[i] != kWater || i >= static_cast<int>(rho_w_.size())) continue;
    const double e = std::abs(rho_w_[i] / p_.density - 1.0);
    if (e > worst) worst = e, at = i;
  }
  Health h;
  h.level = worst / kWarnDeviation;
  // The water's largest speed so far, of every step, against c0 / 10: the weakly compressible
  // water's density error grows as (|v| / c0)^2, and every sound run of chapter 6 stays below
  // 0.05 c0 (the embankment 0.046, 6.2.3 0.024, the validations below 0.002). A particle that
  // runs away between two frames shows here though its density is back near rho_w at the
  // frame.
  const double speed_level = fastest_water_.speed / (kWarnMach * eos_.c0);
  if (speed_level > h.level && speed_level > 1.0) {
    std::ostringstream os;
    os << "a water particle reached " << fastest_water_.speed << " m/s, "
       << 100.0 * fastest_water_.speed / eos_.c0 << " % of the sound speed c0 = " << eos_.c0
       << " m/s (particle " << fastest_water_.id << " at t = " << fastest_water_.time
       << " s, x = " << fastest_water_.x.x << ", " << (D == 2 ? "y" : "z") << " = "
       << fastest_water_.x[D - 1] << " m), where the weakly compressible water needs speeds "
       << "below c0 / 10: either sound_speed is too low for the flow, or the water runs away "
          "there; the pressures and flows near it are not to be trusted";
    h.level = speed_level;
    h.what = os.str();
    return h;
  }
  if (at >= 0 && h.level > 1.0) {
    std::ostringstream os;
    os << "the water's intrinsic density is " << 100.0 * worst << " % off rho_w at particle "
       << s.id[at] << " (x = " << s.x[at].x << ", " << (D == 2 ? "y" : "z") << " = "
       << s.x[at][D - 1] << " m), where a sound run keeps it within about 1 %: either c0 = "
       << eos_.c0 << " m/s is too low for the water's depth and flow (sound_speed at least 10 "
       << "times the larger of sqrt(g H) and the largest speed), or the water runs away there; "
          "the pressures and flows near it are not to be trusted";
    h.what = os.str();
  }
  return h;
}

template class SoilWaterCoupledOf<2>;
template class SoilWaterCoupledOf<3>;

}  // namespace sph::schemes
