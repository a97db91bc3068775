#include "sph/schemes/weakly_compressible.h"

#include <algorithm>
#include <cstring>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sph/core/error.h"
#include "sph/neighbors/parallel_threshold.h"
#include "sph/physics/equation_of_state_tait.h"
#include "sph/terms/weakly_compressible_terms.h"
#include "sph/schemes/time_step_bound.h"

namespace sph::schemes {

template <int D>
WeaklyCompressibleOf<D>::WeaklyCompressibleOf(const Parameters& p, const kernels::Kernel<D>& kernel)
    : p_(p),
      kernel_(kernel),
      body_(p),
      verlet_(kernels::support_of(kernel), 0.5 * p.spacing),
      gauge_force_(p.gauges.size()) {
  if (!p.weakly_compressible())
    throw std::logic_error("weakly compressible scheme: water with SCHEME weakly-compressible");
  fluid_.eos.rho0 = p.density;
  fluid_.eos.gamma = p.tait_gamma;
  fluid_.eos.c0 = p.sound_speed;  // 0: set from the column in prepare()
  fluid_.viscosity = p.viscosity;
  fluid_.h = p.smoothing_length;
  fluid_.dx = p.spacing;
  fluid_.g = p.gravity<D>();
  terms_ = terms::weakly_compressible_terms<D>(p, fluid_);
}

template <int D>
std::vector<std::string> WeaklyCompressibleOf<D>::terms() const {
  std::vector<std::string> t;
  for (const auto& term : terms_) t.push_back(terms::term_line(*term));
  t.push_back("free surface: Shepard sum < " + term_number(p_.free_surface_beta) + " (output flag only)");
  if (!p_.gauges.empty()) t.push_back("force gauges: " + std::to_string(p_.gauges.size()));
  if (body_.varies()) t.push_back(body_.describe());
  return t;
}

template <int D>
void WeaklyCompressibleOf<D>::build_pairs(const Particles& s) {
  // No term of this scheme reads a pair of two wall particles (the wall state is extrapolated
  // from the fluid, the fluid terms loop over fluid rows): the Verlet candidates leave them
  // out, so the pair list built from them has none either.
  verlet_.update(s.x, &wall_);
  neighbors::build_pairs(s.x, verlet_.candidates(), kernel_, pairs_);
}
template <int D>

void WeaklyCompressibleOf<D>::prepare(Particles& s, double time) {
  fluid_.g = body_.at(time);
  if (!s.has_pressure()) throw std::logic_error("weakly compressible scheme needs the pressure field");
  if (p_.sound_speed <= 0) fluid_.eos.c0 = physics::reference_sound_speed(s, fluid_.g);
  const int n = s.size();
  active_.assign(n, 0);
  wall_.assign(n, 0);
  for (int i = 0; i < n; ++i) active_[i] = !s.is_boundary(i);
  for (int i = 0; i < n; ++i) wall_[i] = s.is_boundary(i);
  c_.assign(n, fluid_.eos.c0);
  verlet_.invalidate();
  build_pairs(s);
  accelerations(s);
}
template <int D>

StepBound WeaklyCompressibleOf<D>::stable_step(const Particles& s) const {
  double vmax = 0.0;
  for (int i = 0; i < s.size(); ++i)
    if (!s.is_boundary(i)) vmax = std::max(vmax, norm(s.v[i]));
  BoundInput in;
  in.h = fluid_.h;
  in.signal_speed = fluid_.eos.c0 + vmax;
  in.acceleration = std::max(body_.largest(), max_acc_);
  in.kinematic_viscosity = p_.viscosity / p_.density;
  StepBound b = time_step_bound(in);
  if (std::strncmp(b.limit, "CFL", 3) == 0) b.limit = "sound speed CFL 0.4 h/(c0 + |v|)";
  return b;
}
template <int D>

void WeaklyCompressibleOf<D>::density_rate(Particles& s) {
  terms::RatesOf<D> r{s, pairs_, active_, s.rho, s.v, c_, drho_, acc_, nullptr};
  terms::apply_stage(terms_, terms::Stage::DensityRate, r);
}
template <int D>

void WeaklyCompressibleOf<D>::accelerations(Particles& s) {
  const int n = s.size();
  for (auto& f : gauge_force_) f = V{};
  std::vector<V>* gauges = gauge_force_.empty() ? nullptr : &gauge_force_;
  terms::RatesOf<D> r{s, pairs_, active_, s.rho, s.v, c_, drho_, acc_, gauges};
  terms::apply_stage(terms_, terms::Stage::State, r);
  acc_.assign(n, V{});
  terms::apply_stage(terms_, terms::Stage::Force, r);
  // The body force is the integrator's: the bound takes the largest acceleration of the terms.
  double amax = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!active_[i]) continue;
    amax = std::max(amax, norm(acc_[i]));
    acc_[i] += fluid_.g;
  }
  max_acc_ = amax;
}
template <int D>

void WeaklyCompressibleOf<D>::prepare_output(Particles& s) {
  const int n = s.size();
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    if (s.is_boundary(i)) {
      s.free_surface[i] = 0;
      continue;
    }
    double sum = pairs_.W0 * s.m[i] / s.rho[i];
    for (int k = pairs_.offset[i]; k < pairs_.offset[i + 1]; ++k)
      sum += pairs_.W[k] * s.m[pairs_.j[k]] / s.rho[pairs_.j[k]];
    s.free_surface[i] = sum < p_.free_surface_beta;
  }
}
template <int D>

void WeaklyCompressibleOf<D>::advance(Particles& s, double dt, long step, double time,
                                 StepReport& /*report: no solver, no surface count*/) {
  const int n = s.size();
  if (static_cast<int>(acc_.size()) != n) throw std::logic_error("weakly compressible: prepare first");
  fluid_.g = body_.at(time + dt);   // the force of the end-of-step acceleration
  // Kick and drift (2.122, 2.121); the walls move with their prescribed velocity.
  for (int i = 0; i < n; ++i) {
    if (active_[i]) s.v[i] += acc_[i] * (0.5 * dt);
    s.x[i] += s.v[i] * dt;
  }
  build_pairs(s);
  // The density is a position-like variable of the step: it advances over the whole step with
  // the half-step velocity, between the two kicks. Kicking it with the velocity (both from the
  // same rates) would integrate the acoustic pair rho-v by explicit Euler, which grows at any
  // step; this way the scheme stays symplectic and holds up to the CFL bound.
  density_rate(s);
  for (int i = 0; i < n; ++i)
    if (active_[i]) s.rho[i] += drho_[i] * dt;
  accelerations(s);
  // Second kick (2.123).
  for (int i = 0; i < n; ++i) {
    if (!active_[i]) continue;
    s.v[i] += acc_[i] * (0.5 * dt);
    // The weakly compressible flow holds the density within about M^2 / 2 of rho0 for a Mach
    // number M = |v| / c0 (Monaghan 1994): past M = 0.5 its pressure is no longer the
    // incompressible one and the run would go on with a wrong answer.
    if (norm(s.v[i]) > 0.5 * fluid_.eos.c0) {
      std::ostringstream os;
      os << "speed " << norm(s.v[i]) << " m/s is more than half the sound speed c0 = " << fluid_.eos.c0
         << " m/s (Mach > 0.5: the density error is no longer small); set sound_speed to at "
            "least 10 times the largest speed";
      throw NumericalError(step, time + dt, s.id[i], os.str());
    }
    if (!(std::isfinite(s.rho[i]) && finite(s.v[i])))
      throw NumericalError(step, time + dt, s.id[i],
                           "non-finite density or velocity in the weakly compressible scheme");
    if (s.rho[i] <= 0.5 * p_.density || s.rho[i] >= 1.5 * p_.density) {
      std::ostringstream os;
      os << "density " << s.rho[i] << " kg/m3 is more than 50 % off rho0 = " << p_.density
         << " kg/m3: the flow is faster than the sound speed c0 = " << fluid_.eos.c0
         << " m/s allows (set sound_speed to at least 10 times the largest speed)";
      throw NumericalError(step, time + dt, s.id[i], os.str());
    }
  }
}

template class WeaklyCompressibleOf<2>;
template class WeaklyCompressibleOf<3>;

}  // namespace sph::schemes
