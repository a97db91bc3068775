// Pair list: exactly the candidates closer than the kernel support, with W and grad W of
// the kernel, and rows that mirror each other.
#include "sph/neighbors/pair_list.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

using sph::Vec2;
namespace nb = sph::neighbors;
namespace kn = sph::kernels;

TEST(PairList, KeepsPairsInsideSupportWithKernelValues) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> x(600);
  for (Vec2& p : x) p = {0.3 * u(rng), 0.2 * u(rng)};
  const double h = 0.012;
  for (const char* name : {"bspline", "gauss"}) {
    kn::Kernel2 kernel;
    ASSERT_TRUE(kn::make_kernel(name, h, kernel));
    const double support = kn::support_of(kernel);
    nb::NeighborRows cand, truth;
    nb::cell_search(x, 1.3 * support, cand);  // a Verlet-like superset
    nb::brute_force_search(x, support, truth);
    nb::PairList pl;
    nb::build_pairs(x, cand, kernel, pl);
    ASSERT_EQ(pl.size(), static_cast<int>(x.size()));
    ASSERT_EQ(pl.offset, truth.offset) << name;
    ASSERT_EQ(pl.j, truth.index) << name;
    std::map<std::pair<int, int>, int> where;
    for (int i = 0; i < pl.size(); ++i)
      for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) where[{i, pl.j[k]}] = k;
    std::visit(
        [&](const auto& kk) {
          EXPECT_DOUBLE_EQ(pl.W0, kk.W(0.0));
          for (int i = 0; i < pl.size(); ++i)
            for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
              const int j = pl.j[k];
              const Vec2 d = x[i] - x[j];
              ASSERT_LT(pl.r[k], support);
              EXPECT_DOUBLE_EQ(pl.rij[k].x, d.x);
              EXPECT_DOUBLE_EQ(pl.rij[k].y, d.y);
              EXPECT_NEAR(pl.r[k], sph::norm(d), 1e-15);
              EXPECT_DOUBLE_EQ(pl.W[k], kk.W(pl.r[k]));
              const Vec2 g = d * (kk.dWdr(pl.r[k]) / pl.r[k]);
              EXPECT_NEAR(pl.gradW[k].x, g.x, 1e-12 * std::abs(kk.dWdr(0.5 * h)));
              EXPECT_NEAR(pl.gradW[k].y, g.y, 1e-12 * std::abs(kk.dWdr(0.5 * h)));
              // grad W points from j to i and decreases with distance: r.gradW < 0.
              EXPECT_LT(sph::dot(pl.rij[k], pl.gradW[k]), 0.0);
              // The mirror entry.
              auto it = where.find({j, i});
              ASSERT_NE(it, where.end());
              const int m = it->second;
              EXPECT_EQ(pl.r[m], pl.r[k]);
              EXPECT_EQ(pl.W[m], pl.W[k]);
              EXPECT_EQ(pl.rij[m].x, -pl.rij[k].x);
              EXPECT_EQ(pl.gradW[m].x, -pl.gradW[k].x);
              EXPECT_EQ(pl.gradW[m].y, -pl.gradW[k].y);
            }
        },
        kernel);
    EXPECT_GT(pl.pairs(), 1000);
  }
}

TEST(PairList, CoincidentPointsHaveZeroGradient) {
  std::vector<Vec2> x{{0.1, 0.1}, {0.1, 0.1}};
  nb::NeighborRows cand;
  nb::cell_search(x, 0.05, cand);
  nb::PairList pl;
  nb::build_pairs(x, cand, kn::Kernel2(kn::BSpline<2>(0.01)), pl);
  ASSERT_EQ(pl.pairs(), 2);
  EXPECT_EQ(pl.gradW[0].x, 0.0);
  EXPECT_EQ(pl.gradW[0].y, 0.0);
  EXPECT_DOUBLE_EQ(pl.W[0], pl.W0);
}

TEST(PairList, ThreeDimensionalLatticeSumsToTheNumberDensity) {
  // An interior particle of a cubic lattice: sum_j W_ij dx^3 is close to 1 with the 3D
  // normalisation 3 / (2 pi h^3) of the B-spline (eq. 2.113 corrected), the gradients cancel,
  // and sum_j (x_j - x_i) (x) grad W_ij V_j is close to the identity (the gradient of x).
  const double dx = 0.01;
  std::vector<sph::Vec3> x;
  const int n = 9;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) x.push_back({i * dx, j * dx, k * dx});
  for (const char* name : {"bspline", "cubic"}) {
    sph::kernels::Kernel3 kernel;
    ASSERT_TRUE(sph::kernels::make_kernel(name, 1.3 * dx, kernel));
    sph::neighbors::NeighborRows rows;
    sph::neighbors::cell_search(x, sph::kernels::support_of(kernel), rows);
    sph::neighbors::PairList3 pairs;
    sph::neighbors::build_pairs(x, rows, kernel, pairs);
    const int c = (4 * n + 4) * n + 4;
    double sum = pairs.W0, m[3][3] = {};
    sph::Vec3 g;
    for (int q = pairs.offset[c]; q < pairs.offset[c + 1]; ++q) {
      sum += pairs.W[q];
      g += pairs.gradW[q];
      const sph::Vec3 d = -pairs.rij[q];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) m[a][b] += d[a] * pairs.gradW[q][b] * dx * dx * dx;
    }
    EXPECT_NEAR(sum * dx * dx * dx, 1.0, 0.02) << name;
    EXPECT_LT(sph::norm(g), 1e-9 * sph::norm(pairs.gradW[pairs.offset[c]])) << name;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) EXPECT_NEAR(m[a][b], a == b ? 1.0 : 0.0, 0.02) << name;
    EXPECT_EQ(pairs.offset[c + 1] - pairs.offset[c] > 26, true) << name;
  }
}
