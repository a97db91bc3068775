#include "sph/physics/drag_biot.h"

#include <cmath>

namespace sph::physics {

template <class V>
void apply_biot_drag(const neighbors::PairListOf<V>& cross, const std::vector<char>& soil,
                     const std::vector<double>& im, const std::vector<double>& volume,
                     double coefficient, double dt, std::vector<V>& v) {
  const int n = cross.size();
  for (int i = 0; i < n; ++i) {
    if (!soil[i]) continue;
    for (int k = cross.offset[i]; k < cross.offset[i + 1]; ++k) {
      const int j = cross.j[k];
      const double c = coefficient * volume[i] * volume[j] * cross.W[k];
      const double isum = im[i] + im[j];
      if (!(isum > 0)) continue;
      const double f = -std::expm1(-c * isum * dt);   // 1 - exp(-...)
      const V J = (v[j] - v[i]) * (f / isum);
      v[i] += J * im[i];
      v[j] -= J * im[j];
    }
  }
}

template void apply_biot_drag(const neighbors::PairListOf<Vec2>&, const std::vector<char>&,
                              const std::vector<double>&, const std::vector<double>&, double,
                              double, std::vector<Vec2>&);
template void apply_biot_drag(const neighbors::PairListOf<Vec3>&, const std::vector<char>&,
                              const std::vector<double>&, const std::vector<double>&, double,
                              double, std::vector<Vec3>&);

}  // namespace sph::physics
