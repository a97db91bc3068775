// The released column's initial acceleration (sph/analysis/released_column): the classical
// wide-column limit, the boundary values, and the convergence of the series.
#include "sph/analysis/released_column.h"

#include <gtest/gtest.h>

#include <cmath>

namespace a = sph::analysis;

// A column much wider than high: the face accelerates at (2 g / pi) ln cot(pi y / (4 H)).
TEST(ReleasedColumn, WideColumnFaceMatchesTheClassicalLogarithm) {
  const double H = 0.2, g = 9.8, pi = 3.14159265358979323846;
  for (double y : {0.02, 0.05, 0.1, 0.15}) {
    const double exact = 2 * g / pi * std::log(1.0 / std::tan(pi * y / (4 * H)));
    EXPECT_NEAR(a::released_column_acceleration_x(10.0, y, 10.0, H, g, 200000), exact, 1e-3 * exact)
        << y;
  }
}

TEST(ReleasedColumn, VanishesAtTheWallAndTheTopAndFallsInward) {
  const double A = 0.1, H = 0.2, g = 9.8;
  EXPECT_NEAR(a::released_column_acceleration_x(0.0, 0.1, A, H, g), 0.0, 1e-12);
  EXPECT_NEAR(a::released_column_acceleration_x(A, H, A, H, g), 0.0, 1e-3);
  const double face = a::released_column_acceleration_x(A, 0.1, A, H, g);
  EXPECT_GT(face, a::released_column_acceleration_x(0.09, 0.1, A, H, g));
  EXPECT_GT(a::released_column_acceleration_x(0.09, 0.1, A, H, g),
            a::released_column_acceleration_x(0.05, 0.1, A, H, g));
  // The series has converged at the default length: four times the terms, the same value.
  EXPECT_NEAR(face, a::released_column_acceleration_x(A, 0.1, A, H, g, 80000), 1e-6 * face);
}
