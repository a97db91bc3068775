#include "sph/schemes/projection_isph.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "sph/physics/density_summation.h"
#include "sph/schemes/time_step_bound.h"
#include "sph/terms/projection_terms.h"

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
      g_(p.gravity<D>()),
      body_(p),
      verlet_(kernels::support_of(kernel), 0.5 * p.spacing),
      gauge_force_(p.gauges.size()) {
  terms_ = terms::projection_terms<D>(p_, kernel_, std::move(law), std::move(law_name));
}

template <int D>
std::vector<std::string> ProjectionISPHOf<D>::terms() const {
  std::vector<std::string> t = {"density summation (2.51) at x^n and at x* = x^n + dt u*"};
  for (const auto& term : terms_) t.push_back(terms::term_line(*term));
  if (!p_.gauges.empty()) t.push_back("force gauges: " + std::to_string(p_.gauges.size()));
  if (body_.varies()) t.push_back(body_.describe());
  return t;
}

template <int D>
void ProjectionISPHOf<D>::prepare(Particles& s, double time) {
  g_ = body_.at(time);
  if (!s.has_pressure()) throw std::logic_error("projection scheme needs the pressure field");
  const int n = s.size();
  wall_.assign(n, 0);
  walls_fixed_ = true;
  for (int i = 0; i < n; ++i) {
    wall_[i] = s.is_boundary(i);
    if (wall_[i] && norm2(s.v[i]) > 0) walls_fixed_ = false;
  }
  wall_rho_.clear();
  verlet_.invalidate();
}

template <int D>
void ProjectionISPHOf<D>::summation_at(const Particles& s, std::vector<double>& rho) {
  // A wall particle enters only through its pairs with the material, and through its pairs
  // with the walls near the material (their Neumann rows, the dry walls' pressures). When no
  // wall moves, the pairs of two walls beyond the material's reach (the Verlet list's idle
  // ones, most of a 3D terrain) are left out, and such a wall keeps its density from its
  // wall partners alone, which is then its whole summation, bit for bit. The first build keeps
  // every pair and gives those densities.
  const bool first = walls_fixed_ && wall_rho_.empty();
  verlet_.update(s.x, walls_fixed_ && !first ? &wall_ : nullptr,
                 neighbors::VerletListOf<V>::Skip::Idle);
  neighbors::build_pairs(s.x, verlet_.candidates(), kernel_, pairs_);
  physics::density_summation(pairs_, s.m, rho);
  if (first) {
    physics::density_summation_among(pairs_, s.m, wall_, wall_rho_);
    verlet_.invalidate();
  } else if (walls_fixed_) {
    const std::vector<char>& idle = verlet_.idle();
    const int n = s.size();
    for (int i = 0; i < n; ++i)
      if (idle[i]) rho[i] = wall_rho_[i];
  }
}

template <int D>
StepBound ProjectionISPHOf<D>::stable_step(const Particles& s) const {
  double vmax = 0.0;
  for (int i = 0; i < s.size(); ++i)
    if (!s.is_boundary(i)) vmax = std::max(vmax, norm(s.v[i]));
  BoundInput in;
  in.h = p_.smoothing_length;
  in.signal_speed = vmax;
  in.acceleration = std::max(body_.largest(), max_acc_);
  // The viscous term switches to its implicit form past the explicit limit, so viscosity
  // never bounds the step (book 4.3 runs eta_max = 1e8 Pa s at dt = 0.005 s).
  in.explicit_viscosity = false;
  return time_step_bound(in);
}

template <int D>
void ProjectionISPHOf<D>::advance(Particles& s, double dt, long step, double time,
                                  StepReport& report) {
  using terms::ProjectionStage;
  const int n = s.size();
  const double rho0 = p_.density;
  g_ = body_.at(time + 0.5 * dt);   // both half-kicks of the step take the mid-step force
  for (auto& f : gauge_force_) f = V{};
  terms::ProjectionStepOf<D> st{s,      pairs_, rho_eff_, ustar_,
                                vnew_,  nullptr, gauge_force_.empty() ? nullptr : &gauge_force_,
                                g_,     dt,      step,
                                time,   report};

  // Configuration n: density and the predictor.
  summation_at(s, rho_n_);
  rho_eff_ = rho_n_;
  for (int i = 0; i < n; ++i)
    if (s.is_boundary(i)) rho_eff_[i] = rho0;
  terms::apply_stage(terms_, ProjectionStage::Predictor, st);

  // The density-invariant source needs rho* at the intermediate configuration
  // x* = x^n + dt u* (a second neighbour evaluation; rho^n instead lags the correction by a
  // step and lets a tank at rest drift, we measured 5x larger spurious velocities); with the
  // divergence source alone (alpha = 0) the pressure is solved at x^n (Cummins and Rudman 1999).
  xn_ = s.x;
  if (p_.ppe_alpha > 0) {
    for (int i = 0; i < n; ++i) s.x[i] = xn_[i] + ustar_[i] * dt;
    summation_at(s, rho_star_);
  } else {
    rho_star_ = rho_n_;
  }
  rho_eff_ = rho_star_;
  for (int i = 0; i < n; ++i)
    if (s.is_boundary(i)) rho_eff_[i] = rho0;
  terms::apply_stage(terms_, ProjectionStage::FreeSurface, st);   // sets every flag
  for (int i = 0; i < n; ++i)
    if (s.is_boundary(i)) s.free_surface[i] = 0;
  record_collapse(s, step, time);

  // The projection and what acts after it.
  terms::apply_stage(terms_, ProjectionStage::Pressure, st);
  terms::apply_stage(terms_, ProjectionStage::Correction, st);
  double amax = 0.0;
  for (int i = 0; i < n; ++i)
    if (!s.is_boundary(i)) amax = std::max(amax, norm(vnew_[i] - s.v[i]) / dt);
  max_acc_ = amax;

  // The move, with the velocity the Motion terms leave.
  st.vmove = &vnew_;
  terms::apply_stage(terms_, ProjectionStage::Motion, st);
  for (int i = 0; i < n; ++i) {
    if (s.is_boundary(i)) {
      s.x[i] = xn_[i] + s.v[i] * dt;
    } else {
      s.x[i] = xn_[i] + (s.v[i] + (*st.vmove)[i]) * (0.5 * dt);
    }
  }
  s.v.swap(vnew_);
  s.rho = rho_star_;
  terms::apply_stage(terms_, ProjectionStage::Placement, st);
}

// Below this many flagged particles a surface is too small for a share to mean much.
constexpr int kCollapseMinFlags = 20;
// The share that warns: the runs of make test lose at most 53 % (the resting tank's flicker,
// 30 -> 14 flags), those thrown at a larger DT 75-94 %, and the 10 s tank of make validate,
// whose speeds miss their bound, 74 % once (docs/physics.md).
constexpr double kCollapseWarnShare = 0.7;

template <int D>
void ProjectionISPHOf<D>::record_collapse(const Particles& s, long step, double time) {
  const int n = s.size();
  if (static_cast<int>(free_before_.size()) == n) {
    int of = 0, lost = 0;
    for (int i = 0; i < n; ++i) {
      if (!free_before_[i]) continue;
      ++of;
      lost += !s.free_surface[i];
    }
    const double share = of > 0 ? static_cast<double>(lost) / of : 0.0;
    if (of >= kCollapseMinFlags && share > collapse_.share)
      collapse_ = {share, lost, of, step, time};
  }
  free_before_.assign(s.free_surface.begin(), s.free_surface.end());
}

template <int D>
Health ProjectionISPHOf<D>::health(const Particles&) const {
  Health h;
  h.level = collapse_.share / kCollapseWarnShare;
  if (h.level > 1.0) {
    std::ostringstream os;
    os << "step " << collapse_.step << " (t = " << collapse_.time << " s) unflagged "
       << collapse_.lost << " of the " << collapse_.of
       << " free-surface particles at once: a surface row pressed past rho0 together, and the "
          "pressure solve, without its Dirichlet rows there, throws it. Either the step is too "
          "large for the free surface to settle (reduce DT), or a long run at rest has paired "
          "its surface rows (docs/validation.md, \"Larger steps on water at rest\"); the flow "
          "near the surface is not to be trusted";
    h.what = os.str();
  }
  return h;
}

template class ProjectionISPHOf<2>;
template class ProjectionISPHOf<3>;
template ViscosityLawOf<2> newtonian_viscosity<2>(double);
template ViscosityLawOf<3> newtonian_viscosity<3>(double);

}  // namespace sph::schemes
