#pragma once
// The soil skeleton of the soil-water mode (book 6.1.4, eqs. 6.3-6.5): elastic, with the
// modulus decaying with the accumulated shear strain gamma as the book's 6.2.3 has it ("the
// elastic module decayed"), E(gamma) = E0 / (1 + gamma / gamma_r) (the secant modulus of the
// hyperbolic law of Hardin and Drnevich 1972, used as the increment's modulus; GAMMAREF, 0 =
// no decay), and optionally Drucker-Prager on the effective stress (PHI, COHESION, PSI, TCUT)
// so that a liquefied soil regains strength as its excess pore pressure drains. gamma
// (engineering, sqrt(2 e:e) of the deviatoric increments) is the particle's plastic_strain
// field, written as epsp. A law unit of constitutive_law.h.
#include "sph/physics/drucker_prager.h"
#include "sph/physics/linear_elastic.h"
#include "sph/terms/constitutive_law.h"

namespace sph::terms {

template <int D>
class DecayingElasticLawOf : public ConstitutiveLawOf<D> {
 public:
  // Throws std::invalid_argument when the Drucker-Prager constants do not make a valid law.
  explicit DecayingElasticLawOf(const Parameters& p);
  std::string describe() const override;
  int update(StressFields& st, const std::vector<physics::VelocityGradientOf<D>>& L,
             const std::vector<char>& skip, double dt,
             physics::RotationScheme rotation) const override;
  // The P-wave speed of each particle at its decayed modulus, over rho (walls included, as the
  // solid scheme's rho gives them).
  double wave_speed(const ParticleSetOf<D>& s, const std::vector<double>& rho,
                    std::vector<double>& c) const override;
  bool wave_speed_varies() const override { return gamma_ref_ > 0; }

 private:
  physics::ElasticModuli moduli(double gamma) const;

  double young_, poisson_, gamma_ref_;
  physics::ElasticModuli elastic_;
  bool plastic_ = false;
  physics::DruckerPrager dp_;
  double phi_, cohesion_, psi_;
};

extern template class DecayingElasticLawOf<2>;
extern template class DecayingElasticLawOf<3>;

}  // namespace sph::terms
