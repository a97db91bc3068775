#include "sph/analysis/terzaghi.h"

#include <cmath>

namespace sph::analysis {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kTerms = 400;   // the terms fall as 1/M^2 (u) and 1/M^3 (U) even at T = 0
}

double terzaghi_excess_self_weight(double z, double T) {
  double u = 0.0;
  for (int m = 0; m < kTerms; ++m) {
    const double M = kPi * (2 * m + 1) / 2;
    const double term = 2.0 * ((m % 2) ? -1.0 : 1.0) / (M * M) * std::sin(M * z) * std::exp(-M * M * T);
    u += term;
    if (T > 0 && M * M * T > 50) break;
  }
  return u;
}

double terzaghi_degree_self_weight(double T) {
  double s = 0.0;
  for (int m = 0; m < kTerms; ++m) {
    const double M = kPi * (2 * m + 1) / 2;
    s += 4.0 * ((m % 2) ? -1.0 : 1.0) / (M * M * M) * std::exp(-M * M * T);
    if (T > 0 && M * M * T > 50) break;
  }
  return 1.0 - s;
}

double consolidation_coefficient(double k, double gamma_w, double e_oed, double porosity,
                                 double k_water) {
  const double storage = 1.0 / e_oed + (k_water > 0 ? porosity / k_water : 0.0);
  return k / (gamma_w * storage);
}

}  // namespace sph::analysis
