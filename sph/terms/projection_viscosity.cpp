#include "sph/terms/projection_viscosity.h"

#include <cmath>

#include "sph/physics/viscosity_morris.h"

namespace sph::terms {

template <int D>
ProjectionViscosityOf<D>::ProjectionViscosityOf(const Parameters& p,
                                                physics::ViscosityLawOf<D> law,
                                                std::string law_name)
    : p_(p), law_(std::move(law)), law_name_(std::move(law_name)),
      after_(p.viscous_split != "strang") {
  if (p.mode == Mode::Bingham && p.wall_friction > 0)
    tan_delta_ = std::tan(p.wall_friction * 3.14159265358979323846 / 180.0);
}

template <int D>
std::string ProjectionViscosityOf<D>::describe() const {
  std::string t = std::string("viscosity: ") + law_name_ +
                  (tan_delta_ > 0 ? " (Morris 1997; Coulomb walls: no viscous wall pairs)"
                   : p_.wall_viscosity == "material"
                       ? " (Morris 1997, no-slip walls 2.117-2.120 at the material's viscosity)"
                       : " (Morris 1997, no-slip walls 2.117-2.120)");
  if (tan_delta_ > 0)
    t += "; Coulomb walls, friction angle " + std::to_string(p_.wall_friction).substr(0, 5) +
         " deg: tangential wall force <= tan(delta) N";
  t += after_ ? "; past 0.125 h^2/nu implicit, after the pressure correction, over dt"
              : "; past 0.125 h^2/nu implicit, V(dt/2) P V(dt/2)";
  return t;
}

template <int D>
double ProjectionViscosityOf<D>::explicit_viscous_limit() const {
  const double nu = max_mu_ / p_.density;
  return nu > 0 ? 0.125 * p_.smoothing_length * p_.smoothing_length / nu : 1e300;
}

template <int D>
physics::ViscosityInputOf<D> ProjectionViscosityOf<D>::input(ProjectionStepOf<D>& st,
                                                             physics::WallDragOf<D>* drag) const {
  const bool coulomb = tan_delta_ > 0;
  physics::ViscosityInputOf<D> vin{st.s, st.pairs, st.rho, mu_, p_.smoothing_length, p_.spacing,
                                   p_.noslip_beta_max, !coulomb, drag};
  vin.amg = p_.viscous_solver == "amg";
  vin.amg_reuse = static_cast<int>(p_.amg_reuse);
  vin.central = p_.viscous_form == "central";
  vin.mirror_wall_viscosity = p_.wall_viscosity == "material";
  return vin;
}

template <int D>
void ProjectionViscosityOf<D>::apply(ProjectionStage stage, ProjectionStepOf<D>& st) {
  if (stage == ProjectionStage::Predictor) predictor(st);
  else if (stage == ProjectionStage::Correction && implicit_used_) after_projection(st);
}

template <int D>
void ProjectionViscosityOf<D>::predictor(ProjectionStepOf<D>& st) {
  auto& s = st.s;
  const int n = s.size();
  const double dt = st.dt;
  max_mu_ = law_(s, st.pairs, st.rho, mu_);
  acc_.assign(n, V{});
  const physics::ViscosityInputOf<D> vin = input(st, nullptr);
  st.ustar.resize(n);
  implicit_used_ = tan_delta_ > 0 || dt > explicit_viscous_limit();
  if (!implicit_used_) {
    physics::add_viscous_acceleration(vin, acc_, st.gauges);
    for (int i = 0; i < n; ++i)
      st.ustar[i] = s.is_boundary(i) ? s.v[i] : s.v[i] + (acc_[i] + st.g) * dt;
    return;
  }
  if (after_) {
    // The body force alone here; the viscous step follows the pressure correction, and acts
    // on a velocity that carries g (a flow driven past yield, Poiseuille, starts from it).
    for (int i = 0; i < n; ++i) st.ustar[i] = s.is_boundary(i) ? s.v[i] : s.v[i] + st.g * dt;
    return;
  }
  // Strang splitting V(dt/2) P(dt) V(dt/2): half the viscous step (with half the body force)
  // here, half after the pressure correction. Each half carries its half of g: a second half
  // without forcing would damp a flow driven past yield (Poiseuille) back to rest every step.
  for (int i = 0; i < n; ++i) st.ustar[i] = s.is_boundary(i) ? s.v[i] : s.v[i] + st.g * (0.5 * dt);
  auto stats = solver_.step(vin, 0.5 * dt, 1e-8, 5000, st.ustar);
  st.report.implicit_iterations = stats.iterations;
  st.report.amg_setups += stats.amg_setup;
  if (st.gauges) add_gauge_viscous_force(vin, st.ustar, st);
}

template <int D>
void ProjectionViscosityOf<D>::add_gauge_viscous_force(const physics::ViscosityInputOf<D>& vin,
                                                       std::vector<V>& u,
                                                       ProjectionStepOf<D>& st) {
  // The viscous term reads the particles' velocities: u stands in for them (swapped, not
  // copied), and acc_ takes the accelerations, which only the gauges' sums are wanted from.
  st.s.v.swap(u);
  acc_.assign(st.s.size(), V{});
  physics::add_viscous_acceleration(vin, acc_, st.gauges);
  st.s.v.swap(u);
}

template <int D>
void ProjectionViscosityOf<D>::after_projection(ProjectionStepOf<D>& st) {
  auto& s = st.s;
  const int n = s.size();
  const bool coulomb = tan_delta_ > 0;
  if (coulomb) {
    physics::coulomb_wall_drag(s, st.pairs, st.rho, s.p, tan_delta_, drag_);
    drag_.impulse_factor = after_ ? 1.0 : 2.0;  // the drag of the whole step, in this solve
  }
  const physics::ViscosityInputOf<D> vin = input(st, coulomb ? &drag_ : nullptr);
  if (!after_)
    for (int i = 0; i < n; ++i)
      if (!s.is_boundary(i)) st.vnew[i] += st.g * (0.5 * st.dt);
  auto stats = solver_.step(vin, (after_ ? 1.0 : 0.5) * st.dt, 1e-8, 5000, st.vnew);
  st.report.amg_setups += stats.amg_setup;
  if (coulomb && st.gauges) physics::add_wall_drag_gauge_force(drag_, st.vnew, *st.gauges);
  if (after_) {
    st.report.implicit_iterations = stats.iterations;
    if (st.gauges) add_gauge_viscous_force(vin, st.vnew, st);
  } else {
    st.report.implicit_iterations = std::max(st.report.implicit_iterations, stats.iterations);
  }
}

template class ProjectionViscosityOf<2>;
template class ProjectionViscosityOf<3>;

}  // namespace sph::terms
