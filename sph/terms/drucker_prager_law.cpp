#include "sph/terms/drucker_prager_law.h"

#include <cmath>

#include "sph/terms/constitutive_law_loop.h"
#include "sph/terms/term.h"

namespace sph::terms {

template <int D>
DruckerPragerLawOf<D>::DruckerPragerLawOf(const Parameters& p)
    : phi_(p.friction_angle),
      cohesion_(p.cohesion),
      psi_(p.dilatancy_angle),
      rho0_(p.density),
      el_(physics::elastic_moduli(p.young, p.poisson)),
      dp_(physics::make_drucker_prager(p.young, p.poisson, p.friction_angle, p.cohesion,
                                       p.dilatancy_angle, p.tension_cutoff)) {}

template <int D>
std::string DruckerPragerLawOf<D>::describe() const {
  return "Jaumann rate + Drucker-Prager (2.86-2.91), phi " + term_number(phi_) + " deg, c " +
         term_number(cohesion_) + " Pa, psi " + term_number(psi_) + " deg, tension cut-off " +
         term_number(dp_.tension_cutoff) + " Pa";
}

template <int D>
int DruckerPragerLawOf<D>::update(StressFields& st, const std::vector<physics::VelocityGradientOf<D>>& L,
                                  const std::vector<char>& skip, double dt,
                                  physics::RotationScheme rotation) const {
  using Stress = physics::StressOf<D>;
  using Strain = physics::StrainOf<D>;
  return jaumann_update_all<D>(
      st, L, skip, dt, rotation,
      [&](int, const Stress& a, const Strain& de, double& dplastic, bool& yielded) {
        const physics::DPResultOf<Stress> r = physics::drucker_prager_update(dp_, a, de);
        dplastic = r.plastic_shear;
        yielded = r.kind != physics::DPReturn::Elastic;
        return r.stress;
      });
}

template <int D>
double DruckerPragerLawOf<D>::wave_speed(const ParticleSetOf<D>& s, const std::vector<double>&,
                                         std::vector<double>& c) const {
  return uniform_wave_speed(el_.K, el_.G, rho0_, s.size(), c);
}

template class DruckerPragerLawOf<2>;
template class DruckerPragerLawOf<3>;

}  // namespace sph::terms
