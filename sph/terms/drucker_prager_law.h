#pragma once
// Drucker-Prager elasto-plasticity (EP = 2), book eqs. 2.86-2.91 with the tension cut-off and
// the non-associated flow of physics/drucker_prager.h, as a law unit.
#include "sph/physics/drucker_prager.h"
#include "sph/physics/linear_elastic.h"
#include "sph/terms/constitutive_law.h"

namespace sph::terms {

template <int D>
class DruckerPragerLawOf : public ConstitutiveLawOf<D> {
 public:
  explicit DruckerPragerLawOf(const Parameters& p);
  std::string describe() const override;
  int update(StressFields& st, const std::vector<physics::VelocityGradientOf<D>>& L,
             const std::vector<char>& skip, double dt,
             physics::RotationScheme rotation) const override;
  double wave_speed(const ParticleSetOf<D>& s, const std::vector<double>& rho,
                    std::vector<double>& c) const override;

 private:
  double phi_, cohesion_, psi_, rho0_;
  physics::ElasticModuli el_;
  physics::DruckerPrager dp_;
};

extern template class DruckerPragerLawOf<2>;
extern template class DruckerPragerLawOf<3>;

}  // namespace sph::terms
