#include "sph/analysis/released_column.h"

#include <cmath>

namespace sph::analysis {

double released_column_acceleration_x(double x, double y, double a, double H, double g,
                                      int terms) {
  const double pi = 3.14159265358979323846;
  double s = 0.0;
  for (int n = 0; n < terms; ++n) {
    const double k = (2 * n + 1) * pi / (2 * H);
    // sinh(k x) / cosh(k a), without overflow for the high modes
    const double f = k * a < 300 ? std::sinh(k * x) / std::cosh(k * a)
                                 : std::exp(k * (x - a)) * (1 - std::exp(-2 * k * x));
    s += 2 * g * f * std::cos(k * y) / (H * k);
  }
  return s;
}

}  // namespace sph::analysis
