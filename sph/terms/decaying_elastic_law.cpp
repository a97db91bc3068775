#include "sph/terms/decaying_elastic_law.h"

#include <cmath>

#include "sph/terms/constitutive_law_loop.h"
#include "sph/terms/term.h"

namespace sph::terms {

template <int D>
DecayingElasticLawOf<D>::DecayingElasticLawOf(const Parameters& p)
    : young_(p.young),
      poisson_(p.poisson),
      gamma_ref_(p.shear_strain_reference),
      elastic_(physics::elastic_moduli(p.young, p.poisson)),
      plastic_(p.friction_angle > 0 || p.cohesion > 0),
      phi_(p.friction_angle),
      cohesion_(p.cohesion),
      psi_(p.dilatancy_angle) {
  if (plastic_)
    dp_ = physics::make_drucker_prager(p.young, p.poisson, p.friction_angle, p.cohesion,
                                       p.dilatancy_angle, p.tension_cutoff);
}

template <int D>
physics::ElasticModuli DecayingElasticLawOf<D>::moduli(double gamma) const {
  return gamma_ref_ > 0 ? physics::elastic_moduli(young_ / (1.0 + gamma / gamma_ref_), poisson_)
                        : elastic_;
}

template <int D>
std::string DecayingElasticLawOf<D>::describe() const {
  return "soil: elastic, E " + term_number(young_) + " Pa, nu " + term_number(poisson_) +
         " (6.3-6.5)" +
         (gamma_ref_ > 0 ? ", decaying as E / (1 + gamma / " + term_number(gamma_ref_) +
                               ") (Hardin and Drnevich 1972)"
                         : std::string()) +
         (plastic_ ? ", Drucker-Prager on the effective stress (2.86-2.91), phi " +
                         term_number(phi_) + " deg, c " + term_number(cohesion_) + " Pa, psi " +
                         term_number(psi_) + " deg"
                   : std::string()) +
         ", Jaumann rate";
}

template <int D>
int DecayingElasticLawOf<D>::update(StressFields& st,
                                    const std::vector<physics::VelocityGradientOf<D>>& L,
                                    const std::vector<char>& skip, double dt,
                                    physics::RotationScheme rotation) const {
  using Stress = physics::StressOf<D>;
  using Strain = physics::StrainOf<D>;
  return jaumann_update_all<D>(
      st, L, skip, dt, rotation,
      [&](int i, const Stress& a, const Strain& de, double& dgamma, bool& yielded) {
        // The modulus of the strain reached before this increment.
        const physics::ElasticModuli el = moduli(st.plastic_strain[i]);
        // The accumulated shear strain grows by the deviatoric increment (the decay's gamma).
        dgamma = std::sqrt(2.0 * physics::contract(physics::strain_deviator(de)));
        if (!plastic_) return physics::linear_elastic_update(el, a, de);
        physics::DruckerPrager m = dp_;
        m.elastic = el;
        const physics::DPResultOf<Stress> r = physics::drucker_prager_update(m, a, de);
        yielded = r.kind != physics::DPReturn::Elastic;
        return r.stress;
      });
}

template <int D>
double DecayingElasticLawOf<D>::wave_speed(const ParticleSetOf<D>& s, const std::vector<double>& rho,
                                           std::vector<double>& c) const {
  return state_wave_speed(s.size(), rho, c, [&](int i) { return moduli(s.stress.plastic_strain[i]); });
}

template class DecayingElasticLawOf<2>;
template class DecayingElasticLawOf<3>;

}  // namespace sph::terms
