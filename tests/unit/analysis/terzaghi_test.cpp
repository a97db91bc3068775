// Terzaghi's self-weight consolidation series: its start, its end and a check of the series
// against a direct finite-difference solution of the diffusion equation.
#include "sph/analysis/terzaghi.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace a = sph::analysis;

TEST(Terzaghi, StartsAtTheBuoyantWeightAndEndsConsolidated) {
  for (double z : {0.1, 0.5, 0.9}) EXPECT_NEAR(a::terzaghi_excess_self_weight(z, 0.0), z, 5e-3);
  EXPECT_NEAR(a::terzaghi_excess_self_weight(0.0, 0.3), 0.0, 1e-15);   // drained top
  EXPECT_NEAR(a::terzaghi_degree_self_weight(0.0), 0.0, 1e-6);
  EXPECT_NEAR(a::terzaghi_degree_self_weight(3.0), 1.0, 1e-3);
  EXPECT_LT(a::terzaghi_degree_self_weight(0.1), a::terzaghi_degree_self_weight(0.2));
}

TEST(Terzaghi, SeriesMatchesAFiniteDifferenceSolution) {
  // du/dT = d2u/dz2 on [0, 1], u(0) = 0, du/dz(1) = 0, u(z, 0) = z.
  const int n = 200;
  const double dz = 1.0 / n, dT = 0.2 * dz * dz;
  std::vector<double> u(n + 1);
  for (int i = 0; i <= n; ++i) u[i] = i * dz;
  double T = 0.0;
  while (T < 0.2 - 1e-12) {
    std::vector<double> v = u;
    for (int i = 1; i < n; ++i) v[i] = u[i] + dT / (dz * dz) * (u[i + 1] - 2 * u[i] + u[i - 1]);
    v[n] = u[n] + dT / (dz * dz) * 2 * (u[n - 1] - u[n]);
    v[0] = 0.0;
    u.swap(v);
    T += dT;
  }
  double mean = 0.0;
  for (int i = 0; i <= n; ++i) mean += (i == 0 || i == n ? 0.5 : 1.0) * u[i] * dz;
  EXPECT_NEAR(1.0 - mean / 0.5, a::terzaghi_degree_self_weight(T), 2e-3);
  for (double z : {0.25, 0.5, 1.0})
    EXPECT_NEAR(u[static_cast<int>(z * n)], a::terzaghi_excess_self_weight(z, T), 2e-3);
}
