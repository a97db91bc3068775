#include "sph/schemes/projection_isph.h"

#include <chrono>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sph/core/error.h"
#include "sph/physics/density_summation.h"
#include "sph/physics/free_surface.h"
#include "sph/physics/particle_shifting_lind2012.h"
#include "sph/physics/pressure_gradient.h"
#include "sph/physics/velocity_divergence.h"
#include "sph/physics/viscosity_implicit.h"
#include "sph/physics/viscosity_morris.h"
#include "sph/physics/wall_friction_coulomb.h"
#include "sph/physics/wall_penetration_guard.h"
#include "sph/physics/xsph_monaghan1992.h"
#include "sph/schemes/time_step_bound.h"

namespace sph::schemes {

template <int D>
ViscosityLawOf<D> newtonian_viscosity(double eta) {
  return [eta](const ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>&,
               const std::vector<double>&, std::vector<double>& mu) {
    mu.assign(s.size(), eta);
    return eta;
  };
}

template <int D>
ProjectionISPHOf<D>::ProjectionISPHOf(const Parameters& p, const kernels::Kernel<D>& kernel,
                                      ViscosityLawOf<D> law, std::string law_name)
    : p_(p),
      kernel_(kernel),
      law_(std::move(law)),
      law_name_(std::move(law_name)),
      h_(p.smoothing_length),
      dx_(p.spacing),
      g_(p.gravity<D>()),
      body_(p),
      verlet_(kernels::support_of(kernel), 0.5 * p.spacing),
      gauge_force_(p.gauges.size()) {
  poisson_.set_solver(p.ppe_solver, static_cast<int>(p.amg_reuse));
  if (p.mode == Mode::Bingham && p.wall_friction > 0)
    tan_delta_ = std::tan(p.wall_friction * 3.14159265358979323846 / 180.0);
}

template <int D>
std::vector<std::string> ProjectionISPHOf<D>::terms() const {
  std::vector<std::string> t = {
      "density summation (2.51)",
      "free surface rho < " + std::to_string(p_.free_surface_beta).substr(0, 4) +
          " rho0 (2.115)",
      std::string("viscosity: ") + law_name_ +
          (tan_delta_ > 0 ? " (Morris 1997; Coulomb walls: no viscous wall pairs)"
                          : p_.wall_viscosity == "material"
                                ? " (Morris 1997, no-slip walls 2.117-2.120 at the material's viscosity)"
                                : " (Morris 1997, no-slip walls 2.117-2.120)"),
      std::string("pressure Poisson, Cleary-Monaghan Laplacian, ") +
          (p_.ppe_solver == "amg" ? "CG with BoomerAMG (hypre)" : "ICCG") +
          " (2.45-2.50), source " +
          (p_.ppe_divergence ? "div u*/dt + " + std::to_string(p_.ppe_alpha).substr(0, 5) +
                                   " x density error (Asai 2012)"
                             : "density error (2.45)"),
      "pressure gradient, symmetric form (2.22)"};
  if (p_.xsph > 0) t.push_back("XSPH chi = " + std::to_string(p_.xsph).substr(0, 4) + " (2.116)");
  if (p_.shifting > 0)
    t.push_back("particle shifting A = " + std::to_string(p_.shifting).substr(0, 4) + " (Lind 2012)");
  if (tan_delta_ > 0)
    t.push_back("Coulomb walls, friction angle " + std::to_string(p_.wall_friction).substr(0, 5) +
                " deg: tangential wall force <= tan(delta) N");
  if (!p_.gauges.empty()) t.push_back("force gauges: " + std::to_string(p_.gauges.size()));
  if (body_.varies()) t.push_back(body_.describe());
  return t;
}

template <int D>
void ProjectionISPHOf<D>::prepare(Particles& s, double time) {
  g_ = body_.at(time);
  if (!s.has_pressure()) throw std::logic_error("projection scheme needs the pressure field");
  verlet_.invalidate();
}

template <int D>
double ProjectionISPHOf<D>::explicit_viscous_limit() const {
  const double nu = max_mu_ / p_.density;
  return nu > 0 ? 0.125 * h_ * h_ / nu : 1e300;
}

template <int D>
StepBound ProjectionISPHOf<D>::stable_step(const Particles& s) const {
  double vmax = 0.0;
  for (int i = 0; i < s.size(); ++i)
    if (!s.is_boundary(i)) vmax = std::max(vmax, norm(s.v[i]));
  BoundInput in;
  in.h = h_;
  in.signal_speed = vmax;
  in.acceleration = std::max(body_.largest(), max_acc_);
  // The viscous term switches to its implicit form past the explicit limit, so viscosity
  // never bounds the step (book 4.3 runs eta_max = 1e8 Pa s at dt = 0.005 s).
  in.explicit_viscosity = false;
  return time_step_bound(in);
}

template <int D>
void ProjectionISPHOf<D>::viscous_predictor(Particles& s, double dt, StepReport& report) {
  const int n = s.size();
  max_mu_ = law_(s, pairs_, rho_eff_, mu_);
  acc_.assign(n, V{});
  const bool coulomb = tan_delta_ > 0;
  // Coulomb walls: no viscous wall pairs; the wall acts by its pressure and by the friction
  // drag, which the second (implicit) viscous half-step applies after the pressure solve.
  physics::ViscosityInputOf<D> vin{s, pairs_, rho_eff_, mu_, h_, dx_, p_.noslip_beta_max, !coulomb};
  vin.amg = p_.viscous_solver == "amg";
  vin.amg_reuse = static_cast<int>(p_.amg_reuse);
  vin.central = p_.viscous_form == "central";
  vin.mirror_wall_viscosity = p_.wall_viscosity == "material";
  ustar_.resize(n);
  implicit_used_ = coulomb || dt > explicit_viscous_limit();
  if (!implicit_used_) {
    physics::add_viscous_acceleration(vin, acc_, gauge_force_.empty() ? nullptr : &gauge_force_);
    for (int i = 0; i < n; ++i)
      ustar_[i] = s.is_boundary(i) ? s.v[i] : s.v[i] + (acc_[i] + g_) * dt;
  } else {
    // Strang splitting V(dt/2) P(dt) V(dt/2): half the viscous step (with half the body
    // force) here, half after the pressure correction (advance), so that a stiff (yielding)
    // viscosity also resists the velocity the projection adds; otherwise a Bingham deposit
    // never comes to rest. Each half carries its half of g: a second half without forcing
    // would damp a flow driven past yield (Poiseuille) back to rest every step.
    for (int i = 0; i < n; ++i) ustar_[i] = s.is_boundary(i) ? s.v[i] : s.v[i] + g_ * (0.5 * dt);
    auto st = viscous_solver_.step(vin, 0.5 * dt, 1e-8, 5000, ustar_);
    report.implicit_iterations = st.iterations;
    report.amg_setups += st.amg_setup;
    // The gauges feel the viscous force of the implicit velocities.
    if (!gauge_force_.empty()) {
      std::vector<V> saved = s.v;
      s.v = ustar_;
      std::vector<V> tmp(n);
      physics::add_viscous_acceleration(vin, tmp, &gauge_force_);
      s.v = saved;
    }
  }
}

template <int D>
void ProjectionISPHOf<D>::advance(Particles& s, double dt, long step, double time,
                                  StepReport& report) {
  const int n = s.size();
  const double rho0 = p_.density;
  g_ = body_.at(time + 0.5 * dt);   // both half-kicks of the step take the mid-step force
  for (auto& f : gauge_force_) f = V{};

  // Configuration n: density and viscous predictor.
  verlet_.update(s.x);
  neighbors::build_pairs(s.x, verlet_.candidates(), kernel_, pairs_);
  physics::density_summation(pairs_, s.m, rho_n_);
  rho_eff_ = rho_n_;
  for (int i = 0; i < n; ++i)
    if (s.is_boundary(i)) rho_eff_[i] = rho0;
  viscous_predictor(s, dt, report);

  // The density-invariant source needs rho* at the intermediate configuration
  // x* = x^n + dt u* (a second neighbour evaluation; rho^n instead lags the correction by a
  // step and lets a tank at rest drift, we measured 5x larger spurious velocities); with the
  // divergence source alone (alpha = 0) the pressure is solved at x^n (Cummins and Rudman 1999).
  xn_ = s.x;
  if (p_.ppe_alpha > 0) {
    for (int i = 0; i < n; ++i) s.x[i] = xn_[i] + ustar_[i] * dt;
    verlet_.update(s.x);
    neighbors::build_pairs(s.x, verlet_.candidates(), kernel_, pairs_);
    physics::density_summation(pairs_, s.m, rho_star_);
  } else {
    rho_star_ = rho_n_;
  }
  physics::flag_free_surface(rho_star_, rho0, p_.free_surface_beta, s.free_surface);
  if (p_.free_surface_divr > 0)
    physics::flag_free_surface_divergence(s, pairs_, rho0, p_.free_surface_divr, s.free_surface);
  rho_eff_ = rho_star_;
  for (int i = 0; i < n; ++i)
    if (s.is_boundary(i)) {
      rho_eff_[i] = rho0;
      s.free_surface[i] = 0;
    }

  // Pressure Poisson equation: div u*/dt + alpha (rho0 - rho)/(rho0 dt^2).
  const int max_it = std::max(500, n);
  if (p_.ppe_divergence) physics::velocity_divergence<D>(pairs_, s.m, rho_eff_, ustar_, div_);
  else div_.clear();
  physics::PoissonInputOf<D> pin{s, pairs_, rho_eff_, s.free_surface, div_, p_.ppe_alpha,
                                 rho0, g_, dt, h_};
  const auto solve_start = std::chrono::steady_clock::now();
  const long setups_before = poisson_.amg_setups();
  physics::PoissonStats ps = poisson_.solve(pin, p_.ppe_tolerance, max_it, s.p);
  report.amg_setups += static_cast<int>(poisson_.amg_setups() - setups_before);
  report.solver_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - solve_start).count();
  report.solver_iterations = ps.iterations;
  report.solver_residual = ps.residual;
  if (!ps.converged && !(ps.residual < 1e-3)) {
    std::ostringstream os;
    os << "pressure Poisson solve did not converge (" << ps.iterations << " iterations, residual "
       << ps.residual << "); the time step " << dt << " s may be too large for this scene";
    throw NumericalError(step, time, -1, os.str());
  }
  // Negative pressures are cut to zero (as in MPS, Koshizuka and Oka 1996): a free-surface
  // flow carries no tension, and the truncated support next to the surface otherwise pulls
  // particles into clumps.
  for (int i = 0; i < n; ++i) s.p[i] = std::max(s.p[i], 0.0);

  report.free_surface = 0;
  for (int i = 0; i < n; ++i) report.free_surface += s.free_surface[i];

  // Corrector.
  std::vector<V>& ap = acc_;
  ap.assign(n, V{});
  physics::pressure_acceleration(s, pairs_, rho_eff_, s.p, ap,
                                 gauge_force_.empty() ? nullptr : &gauge_force_);
  std::vector<V>& vnew = vnew_;
  vnew.resize(n);
  for (int i = 0; i < n; ++i) vnew[i] = s.is_boundary(i) ? s.v[i] : ustar_[i] + ap[i] * dt;
  if (implicit_used_) {
    // The second viscous half-step (see viscous_predictor), on the configuration of the
    // pressure solve.
    const bool coulomb = tan_delta_ > 0;
    if (coulomb) {
      physics::coulomb_wall_drag(s, pairs_, rho_eff_, s.p, tan_delta_, drag_);
      drag_.impulse_factor = 2.0;  // the drag of the whole step, in this half
    }
    physics::ViscosityInputOf<D> vin{s, pairs_, rho_eff_, mu_, h_, dx_, p_.noslip_beta_max,
                                     !coulomb, coulomb ? &drag_ : nullptr};
    vin.amg = p_.viscous_solver == "amg";
    vin.amg_reuse = static_cast<int>(p_.amg_reuse);
    vin.central = p_.viscous_form == "central";
    vin.mirror_wall_viscosity = p_.wall_viscosity == "material";
    for (int i = 0; i < n; ++i)
      if (!s.is_boundary(i)) vnew[i] += g_ * (0.5 * dt);
    auto st = viscous_solver_.step(vin, 0.5 * dt, 1e-8, 5000, vnew);
    report.amg_setups += st.amg_setup;
    if (coulomb && !gauge_force_.empty())
      physics::add_wall_drag_gauge_force(drag_, vnew, gauge_force_);
    report.implicit_iterations = std::max(report.implicit_iterations, st.iterations);
  }
  double amax = 0.0;
  for (int i = 0; i < n; ++i)
    if (!s.is_boundary(i)) amax = std::max(amax, norm(vnew[i] - s.v[i]) / dt);
  max_acc_ = amax;
  const std::vector<V>* vmove = &vnew;
  if (p_.xsph > 0) {
    physics::xsph_velocity(s, pairs_, rho_eff_, vnew, p_.xsph, vhat_);
    vmove = &vhat_;
  }
  for (int i = 0; i < n; ++i) {
    if (s.is_boundary(i)) {
      s.x[i] = xn_[i] + s.v[i] * dt;
    } else {
      s.x[i] = xn_[i] + (s.v[i] + (*vmove)[i]) * (0.5 * dt);
    }
  }
  s.v.swap(vnew);
  s.rho = rho_star_;
  if (p_.shifting > 0)
    physics::shift_particles(s, pairs_, rho_eff_, s.free_surface, p_.shifting, h_, dx_, dt,
                             std::visit([&](const auto& k) { return k.W(dx_); }, kernel_));
  report.wall_corrections = physics::guard_wall_penetration(s, pairs_, dx_, 0.25 * dx_);
}

template class ProjectionISPHOf<2>;
template class ProjectionISPHOf<3>;
template ViscosityLawOf<2> newtonian_viscosity<2>(double);
template ViscosityLawOf<3> newtonian_viscosity<3>(double);

}  // namespace sph::schemes
