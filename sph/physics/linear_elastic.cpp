#include "sph/physics/linear_elastic.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sph::physics {

ElasticModuli elastic_moduli(double young, double poisson) {
  if (!(young > 0.0) || !std::isfinite(young))
    throw std::invalid_argument("Young's modulus must be positive and finite, got " +
                                std::to_string(young));
  if (!(poisson > -1.0 && poisson < 0.5))
    throw std::invalid_argument("Poisson's ratio must lie in (-1, 0.5), got " +
                                std::to_string(poisson));
  ElasticModuli m;
  m.lambda = poisson * young / ((1.0 + poisson) * (1.0 - 2.0 * poisson));
  m.G = young / (2.0 * (1.0 + poisson));
  m.K = m.lambda + 2.0 * m.G / 3.0;
  return m;
}

ElasticModuli elastic_moduli_from_bulk(double bulk, double poisson) {
  ElasticModuli m;
  if (!(bulk > 0.0) || !std::isfinite(bulk)) return m;
  m.K = bulk;
  m.G = 3.0 * bulk * (1.0 - 2.0 * poisson) / (2.0 * (1.0 + poisson));
  m.lambda = bulk - 2.0 * m.G / 3.0;
  return m;
}

Stress2 hooke_increment(const ElasticModuli& m, const Strain2& de_in) {
  const Strain2 de = clamp_increment(de_in);
  const double lt = m.lambda * (de.xx + de.yy);
  return {lt + 2.0 * m.G * de.xx, lt + 2.0 * m.G * de.yy, lt, 2.0 * m.G * de.xy};
}

Stress2 linear_elastic_update(const ElasticModuli& m, const Stress2& s, const Strain2& de) {
  return s + hooke_increment(m, de);
}

Stress3 hooke_increment(const ElasticModuli& m, const Strain3& de_in) {
  const Strain3 de = clamp_increment(de_in);
  const double lt = m.lambda * (de.xx + de.yy + de.zz), g2 = 2.0 * m.G;
  return {lt + g2 * de.xx, lt + g2 * de.yy, lt + g2 * de.zz, g2 * de.xy, g2 * de.xz, g2 * de.yz};
}

Stress3 linear_elastic_update(const ElasticModuli& m, const Stress3& s, const Strain3& de) {
  return s + hooke_increment(m, de);
}

}  // namespace sph::physics
