#pragma once
// Modified Cam-Clay (EP = 3), book 4.5.1 with the corrected yield function (physics/
// modified_cam_clay.h), as a law unit: its state variables are the preconsolidation pressure
// pc and the void ratio e, and its stiffness follows the mean stress, so its wave speed is
// taken again each step.
#include "sph/physics/modified_cam_clay.h"
#include "sph/terms/constitutive_law.h"

namespace sph::terms {

template <int D>
class CamClayLawOf : public ConstitutiveLawOf<D> {
 public:
  explicit CamClayLawOf(const Parameters& p);
  std::string describe() const override;
  int update(StressFields& st, const std::vector<physics::VelocityGradientOf<D>>& L,
             const std::vector<char>& skip, double dt,
             physics::RotationScheme rotation) const override;
  double wave_speed(const ParticleSetOf<D>& s, const std::vector<double>& rho,
                    std::vector<double>& c) const override;
  bool wave_speed_varies() const override { return true; }

 private:
  double lambda_, kappa_, M_, e0_;
  physics::CamClay cc_;
};

extern template class CamClayLawOf<2>;
extern template class CamClayLawOf<3>;

}  // namespace sph::terms
