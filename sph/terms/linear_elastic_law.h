#pragma once
// Linear elasticity (EP = 1), book eqs. 2.65-2.70 (physics/linear_elastic.h), as a law unit.
#include "sph/physics/linear_elastic.h"
#include "sph/terms/constitutive_law.h"

namespace sph::terms {

template <int D>
class LinearElasticLawOf : public ConstitutiveLawOf<D> {
 public:
  LinearElasticLawOf(double young, double poisson, double rho0);
  std::string describe() const override;
  int update(StressFields& st, const std::vector<physics::VelocityGradientOf<D>>& L,
             const std::vector<char>& skip, double dt,
             physics::RotationScheme rotation) const override;
  double wave_speed(const ParticleSetOf<D>& s, const std::vector<double>& rho,
                    std::vector<double>& c) const override;

 private:
  double young_, poisson_, rho0_;
  physics::ElasticModuli el_;
};

extern template class LinearElasticLawOf<2>;
extern template class LinearElasticLawOf<3>;

}  // namespace sph::terms
