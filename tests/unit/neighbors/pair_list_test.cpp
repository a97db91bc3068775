// Pair list: exactly the candidates closer than the kernel support, with W and grad W of
// the kernel, and rows that mirror each other.
#include "sph/neighbors/pair_list.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif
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

namespace {
// Random points over a 0.3 x 0.2 box.
std::vector<Vec2> scatter(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> x(n);
  for (Vec2& p : x) p = {0.3 * u(rng), 0.2 * u(rng)};
  return x;
}

void expect_same_lists(const nb::PairList& a, const nb::PairList& b) {
  ASSERT_EQ(a.offset, b.offset);
  ASSERT_EQ(a.j, b.j);
  for (std::size_t k = 0; k < a.j.size(); ++k) {
    ASSERT_EQ(a.r[k], b.r[k]);
    ASSERT_EQ(a.W[k], b.W[k]);
    ASSERT_EQ(a.rij[k].x, b.rij[k].x);
    ASSERT_EQ(a.rij[k].y, b.rij[k].y);
    ASSERT_EQ(a.gradW[k].x, b.gradW[k].x);
    ASSERT_EQ(a.gradW[k].y, b.gradW[k].y);
  }
}
}  // namespace

TEST(PairList, SplitListsAreTheFullListFilteredByTheGroups) {
  // Groups as the soil-water scheme's phases (0 wall, 1 water, 2 soil): list 0 water with
  // itself and the walls, 1 soil with itself and the walls, 2 water-soil; no wall-wall list.
  const std::vector<Vec2> x = scatter(700, 5);
  std::vector<char> group(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) group[i] = static_cast<char>((i * 7) % 3);
  kn::Kernel2 kernel;
  ASSERT_TRUE(kn::make_kernel("bspline", 0.012, kernel));
  nb::NeighborRows cand;
  nb::cell_search(x, 1.3 * kn::support_of(kernel), cand);
  nb::PairList all;
  nb::build_pairs(x, cand, kernel, all);
  const nb::PairSplit split{&group, 3, {-1, 0, 1, 0, 0, 2, 1, 2, 1}};
  nb::PairList lists[3];
  nb::PairList* out[3] = {&lists[0], &lists[1], &lists[2]};
  nb::build_pairs(x, cand, kernel, split, out, 3);
  for (int c = 0; c < 3; ++c) {
    nb::PairList want;
    want.offset.assign(x.size() + 1, 0);
    for (int i = 0; i < all.size(); ++i) {
      for (int k = all.offset[i]; k < all.offset[i + 1]; ++k) {
        if (split.table[group[i] * 3 + group[all.j[k]]] != c) continue;
        want.j.push_back(all.j[k]);
        want.rij.push_back(all.rij[k]);
        want.r.push_back(all.r[k]);
        want.W.push_back(all.W[k]);
        want.gradW.push_back(all.gradW[k]);
      }
      want.offset[i + 1] = static_cast<int>(want.j.size());
    }
    expect_same_lists(lists[c], want);
    EXPECT_EQ(lists[c].W0, all.W0);
  }
  EXPECT_GT(lists[2].pairs(), 0);
}

TEST(PairList, SplitRefusesAnAsymmetricTable) {
  const std::vector<Vec2> x = scatter(50, 2);
  std::vector<char> group(x.size(), 0);
  group[3] = 1;
  kn::Kernel2 kernel;
  ASSERT_TRUE(kn::make_kernel("bspline", 0.012, kernel));
  nb::NeighborRows cand;
  nb::cell_search(x, kn::support_of(kernel), cand);
  nb::PairList a, b;
  nb::PairList* out[2] = {&a, &b};
  EXPECT_THROW(nb::build_pairs(x, cand, kernel, nb::PairSplit{&group, 2, {0, 1, 0, 1}}, out, 2),
               std::invalid_argument);
  EXPECT_THROW(nb::build_pairs(x, cand, kernel, nb::PairSplit{&group, 2, {0, 2, 2, 1}}, out, 2),
               std::invalid_argument);
}

TEST(PairList, SerialAndParallelBuildsAreTheSameBitForBit) {
  // The serial build evaluates each pair once and mirrors it; the parallel one (past the
  // parallel threshold) gives each thread a block of rows, mirrors the pairs inside a block
  // and evaluates those across blocks from both sides. The points are in random order, so
  // about half the pairs cross blocks. On 2 and 3 threads, plain, split and periodic, the
  // lists must not differ from the serial ones.
  const std::vector<Vec2> x = scatter(4000, 9);
  kn::Kernel2 kernel;
  ASSERT_TRUE(kn::make_kernel("bspline", 0.006, kernel));
  nb::NeighborRows cand, cand_periodic;
  nb::cell_search(x, 1.2 * kn::support_of(kernel), cand);
  double lo = x[0].x, hi = x[0].x;
  for (const Vec2& p : x) {
    lo = std::min(lo, p.x);
    hi = std::max(hi, p.x);
  }
  const nb::PeriodicX period{lo, hi - lo + 1e-3};
  nb::periodic_cell_search(x, 1.2 * kn::support_of(kernel), period, cand_periodic);
  std::vector<char> group(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) group[i] = static_cast<char>((i * 7) % 3);
  const nb::PairSplit split{&group, 3, {-1, 0, 1, 0, 0, 2, 1, 2, 1}};
#ifdef _OPENMP
  const int saved = omp_get_max_threads();
  auto build = [&](int threads, nb::PairList& plain, nb::PairList& periodic, nb::PairList* lists) {
    omp_set_num_threads(threads);
    nb::build_pairs(x, cand, kernel, plain);
    nb::build_pairs(x, cand_periodic, kernel, periodic, period);
    nb::PairList* out[3] = {&lists[0], &lists[1], &lists[2]};
    nb::build_pairs(x, cand, kernel, split, out, 3);
  };
  nb::PairList serial, serial_periodic, serial_lists[3];
  build(1, serial, serial_periodic, serial_lists);
  EXPECT_GT(serial_periodic.pairs(), serial.pairs());   // pairs across the periodic ends
  for (int threads : {2, 3}) {
    SCOPED_TRACE(threads);
    nb::PairList parallel, parallel_periodic, parallel_lists[3];
    build(threads, parallel, parallel_periodic, parallel_lists);
    expect_same_lists(serial, parallel);
    expect_same_lists(serial_periodic, parallel_periodic);
    for (int c = 0; c < 3; ++c) expect_same_lists(serial_lists[c], parallel_lists[c]);
  }
  omp_set_num_threads(saved);
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}
