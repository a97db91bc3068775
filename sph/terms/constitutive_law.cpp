#include "sph/terms/constitutive_law.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sph/terms/cam_clay_law.h"
#include "sph/terms/decaying_elastic_law.h"
#include "sph/terms/drucker_prager_law.h"
#include "sph/terms/linear_elastic_law.h"

namespace sph::terms {

double uniform_wave_speed(double K, double G, double rho0, int n, std::vector<double>& c) {
  const double v = std::sqrt((K + 4.0 * G / 3.0) / rho0);
  c.assign(n, v);
  return v;
}

template <int D>
std::unique_ptr<ConstitutiveLawOf<D>> make_constitutive_law(const Parameters& p) {
  switch (p.mode) {
    case Mode::Elastic: return std::make_unique<LinearElasticLawOf<D>>(p.young, p.poisson, p.density);
    case Mode::DruckerPrager: return std::make_unique<DruckerPragerLawOf<D>>(p);
    case Mode::CamClay: return std::make_unique<CamClayLawOf<D>>(p);
    case Mode::SoilWater: return std::make_unique<DecayingElasticLawOf<D>>(p);
    default: break;
  }
  throw std::logic_error(std::string("no constitutive law for mode ") + mode_name(p.mode));
}

template std::unique_ptr<ConstitutiveLawOf<2>> make_constitutive_law<2>(const Parameters&);
template std::unique_ptr<ConstitutiveLawOf<3>> make_constitutive_law<3>(const Parameters&);

}  // namespace sph::terms
