#include "sph/terms/pressure_projection.h"

#include <algorithm>
#include <chrono>
#include <sstream>

#include "sph/core/error.h"
#include "sph/physics/pressure_gradient.h"
#include "sph/physics/velocity_divergence.h"

namespace sph::terms {

template <int D>
PressureProjectionOf<D>::PressureProjectionOf(const Parameters& p)
    : p_(p), surface_depth_(free_surface_depth_of(p)) {
  poisson_.set_solver(p.ppe_solver, static_cast<int>(p.amg_reuse));
}

template <int D>
std::string PressureProjectionOf<D>::describe() const {
  return std::string("pressure Poisson, Cleary-Monaghan Laplacian, ") +
         (p_.ppe_solver == "amg" ? "CG with BoomerAMG (hypre)" : "ICCG") + " (2.45-2.50), source " +
         (p_.ppe_divergence ? "div u*/dt + " + std::to_string(p_.ppe_alpha).substr(0, 5) +
                                  " x density error (Asai 2012)"
                            : "density error (2.45)") +
         "; pressure gradient, symmetric form (2.22)" +
         (surface_depth_ > 0 ? "; free-surface particles at p = rho0 |g| " + term_number(surface_depth_) +
                                   " dx (their depth)"
                             : std::string());
}

template <int D>
void PressureProjectionOf<D>::apply(ProjectionStage stage, ProjectionStepOf<D>& st) {
  if (stage != ProjectionStage::Pressure) return;
  auto& s = st.s;
  const int n = s.size();
  const double dt = st.dt;
  // Pressure Poisson equation: div u*/dt + alpha (rho0 - rho)/(rho0 dt^2).
  const int max_it = std::max(500, n);
  if (p_.ppe_divergence) physics::velocity_divergence<D>(st.pairs, s.m, st.rho, st.ustar, div_);
  else div_.clear();
  physics::PoissonInputOf<D> pin{s, st.pairs, st.rho, s.free_surface, div_, p_.ppe_alpha,
                                 p_.density, st.g, dt, p_.smoothing_length};
  pin.surface_pressure = p_.density * norm(st.g) * surface_depth_ * p_.spacing;
  const auto solve_start = std::chrono::steady_clock::now();
  const long setups_before = poisson_.amg_setups();
  physics::PoissonStats ps = poisson_.solve(pin, p_.ppe_tolerance, max_it, s.p);
  st.report.amg_setups += static_cast<int>(poisson_.amg_setups() - setups_before);
  st.report.solver_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - solve_start).count();
  st.report.solver_iterations = ps.iterations;
  st.report.solver_residual = ps.residual;
  if (!ps.converged && !(ps.residual < 1e-3)) {
    std::ostringstream os;
    os << "pressure Poisson solve did not converge (" << ps.iterations << " iterations, residual "
       << ps.residual << "); the time step " << dt << " s may be too large for this scene";
    throw NumericalError(st.step, st.time, -1, os.str());
  }
  for (int i = 0; i < n; ++i) s.p[i] = std::max(s.p[i], 0.0);
  st.report.free_surface = 0;
  for (int i = 0; i < n; ++i) st.report.free_surface += s.free_surface[i];

  // The corrected velocity.
  ap_.assign(n, V{});
  physics::pressure_acceleration(s, st.pairs, st.rho, s.p, ap_, st.gauges);
  st.vnew.resize(n);
  for (int i = 0; i < n; ++i) st.vnew[i] = s.is_boundary(i) ? s.v[i] : st.ustar[i] + ap_[i] * dt;
}

template class PressureProjectionOf<2>;
template class PressureProjectionOf<3>;

}  // namespace sph::terms
