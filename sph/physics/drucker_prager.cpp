#include "sph/physics/drucker_prager.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sph::physics {

namespace {
constexpr double kPi = 3.14159265358979323846;
double matching_root(double tan_a) { return std::sqrt(9.0 + 12.0 * tan_a * tan_a); }
}  // namespace

double dp_alpha(double angle_deg) {
  const double t = std::tan(angle_deg * kPi / 180.0);
  return t / matching_root(t);
}

double dp_k(double phi_deg, double cohesion) {
  const double t = std::tan(phi_deg * kPi / 180.0);
  return 3.0 * cohesion / matching_root(t);
}

DruckerPrager make_drucker_prager(double young, double poisson, double phi_deg,
                                  double cohesion, double psi_deg, double tension_cutoff) {
  if (!(phi_deg >= 0.0 && phi_deg < 90.0))
    throw std::invalid_argument("friction angle must lie in [0, 90) degrees, got " +
                                std::to_string(phi_deg));
  if (!(psi_deg >= 0.0 && psi_deg <= phi_deg))
    throw std::invalid_argument("dilatancy angle must lie in [0, phi], got " +
                                std::to_string(psi_deg));
  if (!(cohesion >= 0.0) || !std::isfinite(cohesion))
    throw std::invalid_argument("cohesion must be non-negative, got " + std::to_string(cohesion));
  if (std::isnan(tension_cutoff)) throw std::invalid_argument("tension cut-off is NaN");
  DruckerPrager m;
  m.elastic = elastic_moduli(young, poisson);
  m.alpha_phi = dp_alpha(phi_deg);
  m.k_c = dp_k(phi_deg, cohesion);
  m.alpha_psi = dp_alpha(psi_deg);
  m.tension_cutoff = tension_cutoff;
  if (m.alpha_phi > 0.0) m.tension_cutoff = std::min(tension_cutoff, m.k_c / (3.0 * m.alpha_phi));
  return m;
}

namespace {

template <class S>
double yield_of(const DruckerPrager& m, const S& s) {
  return m.alpha_phi * trace(s) + sqrt_j2(s) - m.k_c;
}

template <class S>
double yield_scale_of(const DruckerPrager& m, const S& s) {
  return std::max(1.0, m.k_c + std::fabs(m.alpha_phi * trace(s)) + sqrt_j2(s));
}

template <class S>
DPResultOf<S> update(const DruckerPrager& m, const S& s, const StrainOfStress<S>& de) {
  const ElasticModuli& el = m.elastic;
  const S trial = s + hooke_increment(el, de);
  const double mean_tr = mean_stress(trial);
  const S dev_tr = deviator(trial);
  const double j_tr = std::sqrt(0.5 * contract(dev_tr));

  DPResultOf<S> r;
  double mean = mean_tr, j = j_tr;
  const double f_tr = 3.0 * m.alpha_phi * mean_tr + j_tr - m.k_c;
  if (f_tr > 0.0) {
    const double H = 9.0 * el.K * m.alpha_phi * m.alpha_psi;
    const double dlambda = f_tr / (H + el.G);
    // For alpha_phi = 0, j_tr - G dlambda = k_c >= 0 in exact arithmetic; rounding may make
    // it -0 when k_c = 0, so that case never goes to the (then undefined) apex.
    if (j_tr - el.G * dlambda >= 0.0 || !(m.alpha_phi > 0.0)) {
      // j_tr - G dlambda, written without the cancellation (exactly k_c for alpha_phi = 0).
      j = std::max(0.0, (j_tr * H + el.G * (m.k_c - 3.0 * m.alpha_phi * mean_tr)) / (H + el.G));
      mean = mean_tr - 3.0 * el.K * m.alpha_psi * dlambda;
      r.kind = DPReturn::Cone;
    } else {
      j = 0.0;
      mean = m.k_c / (3.0 * m.alpha_phi);
      r.kind = DPReturn::Apex;
    }
  }
  if (mean > m.tension_cutoff) {
    mean = m.tension_cutoff;
    j = std::min(j_tr, std::max(0.0, m.k_c - 3.0 * m.alpha_phi * mean));
    r.kind = DPReturn::Tension;
  }
  if (r.kind == DPReturn::Elastic) {
    r.stress = trial;
    return r;
  }
  const double scale = j_tr > 0.0 ? j / j_tr : 0.0;
  const S dev = dev_tr * scale;
  r.stress = isotropic_plus(mean, dev);
  // Plastic strain = C^-1 (sigma_tr - sigma): deviatoric part (s_tr - s) / 2G, volumetric
  // part 3 (mean_tr - mean) / 3K.
  const S dep = (dev_tr - dev) * (el.G > 0.0 ? 1.0 / (2.0 * el.G) : 0.0);
  r.plastic_shear = std::sqrt(2.0 / 3.0 * contract(dep));
  r.plastic_volumetric = el.K > 0.0 ? (mean_tr - mean) / el.K : 0.0;
  return r;
}

}  // namespace

double dp_yield(const DruckerPrager& m, const Stress2& s) { return yield_of(m, s); }
double dp_yield(const DruckerPrager& m, const Stress3& s) { return yield_of(m, s); }
double dp_yield_scale(const DruckerPrager& m, const Stress2& s) { return yield_scale_of(m, s); }
double dp_yield_scale(const DruckerPrager& m, const Stress3& s) { return yield_scale_of(m, s); }

DPResult drucker_prager_update(const DruckerPrager& m, const Stress2& s, const Strain2& de) {
  return update(m, s, de);
}
DPResultOf<Stress3> drucker_prager_update(const DruckerPrager& m, const Stress3& s,
                                          const Strain3& de) {
  return update(m, s, de);
}

}  // namespace sph::physics
