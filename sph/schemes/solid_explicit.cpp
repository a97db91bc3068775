#include "sph/schemes/solid_explicit.h"

#include <algorithm>
#include <cstring>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sph/core/error.h"
#include "sph/neighbors/parallel_threshold.h"
#include "sph/physics/continuity_rate.h"
#include "sph/physics/density_summation.h"
#include "sph/physics/solid_boundary.h"
#include "sph/physics/stress_fields.h"
#include "sph/physics/stress_divergence.h"
#include "sph/physics/velocity_gradient.h"
#include "sph/physics/wall_stress_extrapolation.h"
#include "sph/schemes/time_step_bound.h"
#include "sph/terms/solid_terms.h"

namespace sph::schemes {

namespace {

// The densities the terms see: the boundary at rho0 (its summation is truncated outward),
// the material never below 1e-3 rho0 (a particle torn loose keeps a finite 1/rho^2).
template <int D>
void effective_density(const ParticleSetOf<D>& s, double rho0, std::vector<double>& rho) {
  rho.resize(s.size());
  for (int i = 0; i < s.size(); ++i)
    rho[i] = s.is_boundary(i) ? rho0 : std::max(s.rho[i], 1e-3 * rho0);
}

}  // namespace

template <int D>
SolidExplicitOf<D>::SolidExplicitOf(const Parameters& p, const kernels::Kernel<D>& kernel)
    : p_(p),
      kernel_(kernel),
      h_(p.smoothing_length),
      dx_(p.spacing),
      g_(p.gravity<D>()),
      body_(p),
      verlet_(kernels::support_of(kernel), 0.5 * p.spacing) {
  if (!is_elastoplastic(p.mode)) throw std::logic_error("solid scheme needs an EP mode");
  try {
    law_ = terms::make_constitutive_law<D>(p);
  } catch (const std::invalid_argument& e) {
    throw InputError({"2.dat", 0, "material"}, e.what());
  }
  corrected_divergence_ = p.stress_divergence == "corrected";
  av_ = terms::solid_artificial_viscosity(p);
  const double w_dx = std::visit([&](const auto& k) { return k.W(p.spacing); }, kernel_);
  terms_ = terms::solid_terms<D>(p, w_dx, &C_);
  gauge_force_.assign(p.gauges.size(), V{});
}

template <int D>
std::vector<std::string> SolidExplicitOf<D>::terms() const {
  std::vector<std::string> t;
  const char* cont[] = {"", "density summation (2.51)", "normalised density summation (2.52)",
                        "continuity, rate form (2.55)"};
  t.push_back(cont[std::clamp<long>(p_.continuity, 1, 3)]);
  t.push_back(std::string("velocity gradient, strain rate and spin (2.96-2.98, corrected)") +
              (p_.gradient_correction ? ", kernel-gradient correction everywhere" : ""));
  t.push_back(law_->describe());
  for (const auto& term : terms_) t.push_back(terms::term_line(*term));
  t.push_back(p_.wall_stress == "extrapolated"
                  ? "boundary: prescribed velocity per pnbf; walls at rest: stress extrapolated from the material (Adami 2012 / Bui 2021)"
              : p_.wall_stress == "integrated"
                  ? "boundary: prescribed velocity per pnbf, own stress from a corrected gradient (docs/physics-ep.md)"
                  : p_.mode == Mode::Elastic
                        ? "boundary: prescribed velocity per pnbf, own stress from a corrected gradient (elastic: bonded supports)"
                        : "boundary: prescribed velocity per pnbf; stress extrapolated from the material when every wall is at rest (Adami 2012 / Bui 2021), else integrated");
  if (!p_.gauges.empty()) t.push_back("force gauges: " + std::to_string(p_.gauges.size()));
  if (body_.varies()) t.push_back(body_.describe());
  return t;
}

template <int D>
void SolidExplicitOf<D>::build_pairs(const Particles& s) {
  // With the wall stress extrapolated (every wall at rest), a wall beyond the material's reach
  // takes no part: its stress, presented velocity and density come from its material
  // partners, and its kernel correction and velocity gradient are read only through pairs
  // with the material. The pairs of two such walls (the Verlet list's idle ones) are left
  // out; a wall near the material keeps its whole row.
  verlet_.update(s.x, extrapolate_ ? &boundary_ : nullptr,
                 neighbors::VerletListOf<V>::Skip::Idle);
  neighbors::build_pairs(s.x, verlet_.candidates(), kernel_, pairs_);
}

template <int D>
void SolidExplicitOf<D>::prepare(Particles& s, double time) {
  g_ = body_.at(time);
  if (!s.has_stress()) throw std::logic_error("solid scheme needs the stress fields");
  if (s.has_pressure()) throw std::logic_error("solid scheme: a pressure field is allocated");
  if (p_.mode == Mode::CamClay && (s.stress.pc.empty() || s.stress.void_ratio.empty()))
    throw std::logic_error("Cam-Clay needs pc and the void ratio");
  const int n = s.size();
  active_.assign(n, 0);
  boundary_.assign(n, 0);
  v_prescribed_ = s.v;
  for (int i = 0; i < n; ++i) {
    active_[i] = !s.is_boundary(i);
    boundary_[i] = s.is_boundary(i);
  }
  bool walls_at_rest = true;
  for (int i = 0; i < n; ++i)
    if (s.is_boundary(i) && norm2(v_prescribed_[i]) > 0.0) walls_at_rest = false;
  // auto: a plastic material flows over walls at rest (a floor under a runout) and takes its
  // wall stress from the material; an elastic body is bonded to its supports (a clamped plate:
  // the integrated wall stress clamps it, the extrapolated one let the period grow by 2.3 %),
  // and a driven frame drags the material by its own stress.
  extrapolate_ = p_.wall_stress == "extrapolated" ||
                 (p_.wall_stress == "auto" && walls_at_rest && p_.mode != Mode::Elastic);
  extrapolated_.assign(n, 0);
  if (extrapolate_)
    for (int i = 0; i < n; ++i) extrapolated_[i] = s.is_boundary(i);
  verlet_.invalidate();
  build_pairs(s);
  effective_density(s, p_.density, rho_eff_);
  if (extrapolate_) physics::extrapolate_wall_stress(s, pairs_, rho_eff_, g_, extrapolated_);
  physics::boundary_presented_velocity(s, pairs_, rho_eff_, s.v, v_prescribed_, v_seen_);
  update_wave_speed(s);
  update_correction(s);
  acceleration(s);
  // A restart (RESTART.DAT, a checkpoint) carries the acceleration of the step it stopped
  // after: that one saw the half-step velocities in its viscosity, which the state does not
  // hold, so it is taken as saved and the run continues as the unbroken one would.
  if (static_cast<int>(s.a.size()) == n) {
    double amax = 0.0;
    for (int i = 0; i < n; ++i) {
      if (!active_[i]) continue;
      acc_[i] = s.a[i];
      amax = std::max(amax, norm(acc_[i] - g_));
    }
    max_acc_ = amax;
  }
}

template <int D>
void SolidExplicitOf<D>::update_wave_speed(const Particles& s) {
  c_max_ = law_->wave_speed(s, rho_eff_, c_);
}

template <int D>
StepBound SolidExplicitOf<D>::stable_step(const Particles& s) const {
  double vmax = 0.0;
  for (int i = 0; i < s.size(); ++i) vmax = std::max(vmax, norm(s.v[i]));
  BoundInput in;
  in.h = h_;
  in.signal_speed = c_max_ + vmax;   // the elastic wave plus the material's own motion
  in.acceleration = std::max(body_.largest(), max_acc_);
  in.explicit_viscosity = false;     // no physical viscosity in the solid modes
  StepBound b = time_step_bound(in);
  if (std::strncmp(b.limit, "CFL", 3) == 0) b.limit = "elastic wave CFL 0.4 h/(c + |v|)";
  return b;
}

template <int D>
void SolidExplicitOf<D>::update_density(Particles& s, double dt) {
  switch (p_.continuity) {
    case 2: {
      physics::density_summation_normalised(pairs_, s.m, rho_eff_, rho_sum_);
      for (int i = 0; i < s.size(); ++i)
        if (!s.is_boundary(i)) s.rho[i] = rho_sum_[i];
      break;
    }
    case 3:
      physics::continuity_rate(pairs_, s.m, v_seen_, drho_);
      for (int i = 0; i < s.size(); ++i)
        if (!s.is_boundary(i))
          s.rho[i] = std::clamp(s.rho[i] + dt * drho_[i], 1e-3 * p_.density, 1e3 * p_.density);
      break;
    default: {
      physics::density_summation(pairs_, s.m, rho_sum_);
      for (int i = 0; i < s.size(); ++i)
        if (!s.is_boundary(i)) s.rho[i] = rho_sum_[i];
      break;
    }
  }
  effective_density(s, p_.density, rho_eff_);
}

template <int D>
void SolidExplicitOf<D>::update_correction(const Particles& s) {
  if (corrected_divergence_) physics::kernel_correction(pairs_, s.m, rho_eff_, C_);
}

template <int D>
void SolidExplicitOf<D>::update_stress(Particles& s, double dt, StepReport& report) {
  if (p_.gradient_correction) corrected_.assign(s.size(), 1);
  const std::vector<char>& flags = p_.gradient_correction ? corrected_ : boundary_;
  if (corrected_divergence_)   // the correction of this step is at hand
    physics::velocity_gradient(pairs_, s.m, rho_eff_, v_seen_, flags, C_, L_);
  else
    physics::velocity_gradient(pairs_, s.m, rho_eff_, v_seen_, flags, L_);
  // The law's update over the whole phase (terms/constitutive_law.h); the walls whose stress
  // is extrapolated are set from the material below.
  report.plastic = law_->update(s.stress, L_, extrapolated_, dt, rotation_);
  if (extrapolate_) physics::extrapolate_wall_stress(s, pairs_, rho_eff_, g_, extrapolated_);
}

template <int D>
void SolidExplicitOf<D>::acceleration(Particles& s) {
  const int n = s.size();
  acc_.assign(n, V{});
  const bool corrected = corrected_divergence_;
  // The force terms (terms/solid_terms.cpp) over the densities and velocities the pairs see.
  terms::RatesOf<D> r{s, pairs_, active_, rho_eff_, v_seen_, c_, drho_, acc_, nullptr};
  terms::apply_stage(terms_, terms::Stage::Force, r);
  double amax = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!active_[i]) continue;
    amax = std::max(amax, norm(acc_[i]));
    acc_[i] = acc_[i] + g_;
  }
  max_acc_ = amax;

  // Force of the material on each gauge: minus the stress and viscous pair forces the gauge's
  // particles exert on their material neighbours [N/m].
  if (!gauge_force_.empty()) {
    for (auto& f : gauge_force_) f = V{};
    const StressFields& st = s.stress;
    for (int i = 0; i < n; ++i) {
      if (!active_[i]) continue;
      const double ri2 = 1.0 / (rho_eff_[i] * rho_eff_[i]);
      for (int k = pairs_.offset[i]; k < pairs_.offset[i + 1]; ++k) {
        const int j = pairs_.j[k];
        if (s.gauge[j] <= 0) continue;
        const double rj2 = 1.0 / (rho_eff_[j] * rho_eff_[j]);
        const double pi = physics::monaghan_pi(av_, v_seen_[i] - v_seen_[j], pairs_.rij[k],
                                               0.5 * (c_[i] + c_[j]),
                                               0.5 * (rho_eff_[i] + rho_eff_[j]));
        const double txx = st.sxx[i] * ri2 + st.sxx[j] * rj2 - pi;
        const double tyy = st.syy[i] * ri2 + st.syy[j] * rj2 - pi;
        const double txy = st.sxy[i] * ri2 + st.sxy[j] * rj2;
        const V g = pairs_.gradW[k];
        V f;
        if (corrected) {
          f = physics::stress_times(st, i, ri2, physics::corrected(C_[i], g)) +
              physics::stress_times(st, j, rj2, physics::corrected(C_[j], g)) - g * pi;
        } else if constexpr (D == 2) {
          f = {txx * g.x + txy * g.y, txy * g.x + tyy * g.y};
        } else {
          const double tzz = st.szz[i] * ri2 + st.szz[j] * rj2 - pi;
          const double txz = st.sxz[i] * ri2 + st.sxz[j] * rj2;
          const double tyz = st.syz[i] * ri2 + st.syz[j] * rj2;
          f = {txx * g.x + txy * g.y + txz * g.z, txy * g.x + tyy * g.y + tyz * g.z,
               txz * g.x + tyz * g.y + tzz * g.z};
        }
        gauge_force_[s.gauge[j] - 1] = gauge_force_[s.gauge[j] - 1] - f * (s.m[i] * s.m[j]);
      }
    }
  }
}

template <int D>
void SolidExplicitOf<D>::advance(Particles& s, double dt, long step, double time,
                                 StepReport& report) {
  const int n = s.size();
  if (static_cast<int>(acc_.size()) != n) throw std::logic_error("solid scheme: prepare first");
  g_ = body_.at(time + dt);   // the force of the end-of-step acceleration
  // Kick and drift (2.122, 2.121).
  for (int i = 0; i < n; ++i) {
    if (active_[i]) {
      s.v[i] = s.v[i] + acc_[i] * (0.5 * dt);
      s.x[i] = s.x[i] + s.v[i] * dt;
    } else {
      s.x[i] = s.x[i] + v_prescribed_[i] * dt;
    }
  }
  build_pairs(s);
  effective_density(s, p_.density, rho_eff_);
  physics::boundary_presented_velocity(s, pairs_, rho_eff_, s.v, v_prescribed_, v_seen_);
  update_density(s, dt);
  update_correction(s);
  update_stress(s, dt, report);
  if (law_->wave_speed_varies()) update_wave_speed(s);
  acceleration(s);
  // Second kick (2.123).
  for (int i = 0; i < n; ++i) {
    if (active_[i]) s.v[i] = s.v[i] + acc_[i] * (0.5 * dt);
    else s.v[i] = v_seen_[i];
  }
  for (int i = 0; i < n; ++i)
    if (active_[i] && !(std::isfinite(s.rho[i]) && sph::finite(acc_[i])))
      throw NumericalError(step, time + dt, s.id[i],
                           "non-finite density or acceleration in the solid scheme");
  s.a.assign(acc_.begin(), acc_.end());   // for checkpoints (see prepare)
}

template class SolidExplicitOf<2>;
template class SolidExplicitOf<3>;

}  // namespace sph::schemes
