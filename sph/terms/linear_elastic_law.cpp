#include "sph/terms/linear_elastic_law.h"

#include <cmath>

#include "sph/terms/constitutive_law_loop.h"
#include "sph/terms/term.h"

namespace sph::terms {

template <int D>
LinearElasticLawOf<D>::LinearElasticLawOf(double young, double poisson, double rho0)
    : young_(young), poisson_(poisson), rho0_(rho0), el_(physics::elastic_moduli(young, poisson)) {}

template <int D>
std::string LinearElasticLawOf<D>::describe() const {
  return "Jaumann rate (2.92-2.101) + linear elasticity (2.65-2.70), E " + term_number(young_) +
         " Pa, nu " + term_number(poisson_);
}

template <int D>
int LinearElasticLawOf<D>::update(StressFields& st, const std::vector<physics::VelocityGradientOf<D>>& L,
                                  const std::vector<char>& skip, double dt,
                                  physics::RotationScheme rotation) const {
  using Stress = physics::StressOf<D>;
  using Strain = physics::StrainOf<D>;
  return jaumann_update_all<D>(st, L, skip, dt, rotation,
                               [&](int, const Stress& a, const Strain& de, double&, bool&) {
                                 return physics::linear_elastic_update(el_, a, de);
                               });
}

// One speed for the whole body, at the material's density rho0.
template <int D>
double LinearElasticLawOf<D>::wave_speed(const ParticleSetOf<D>& s, const std::vector<double>&,
                                         std::vector<double>& c) const {
  return uniform_wave_speed(el_.K, el_.G, rho0_, s.size(), c);
}

template class LinearElasticLawOf<2>;
template class LinearElasticLawOf<3>;

}  // namespace sph::terms
