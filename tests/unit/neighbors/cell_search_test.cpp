// Linked-cell search against the all-pairs reference.
#include "sph/neighbors/cell_search.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <random>

#ifdef _OPENMP
#include <omp.h>
#endif

using sph::Vec2;
using sph::Vec3;
using sph::neighbors::NeighborRows;

namespace {

template <class V>
void expect_same_rows(const std::vector<V>& x, double radius) {
  NeighborRows a, b;
  sph::neighbors::cell_search(x, radius, a);
  sph::neighbors::brute_force_search(x, radius, b);
  ASSERT_EQ(a.offset.size(), x.size() + 1);
  ASSERT_EQ(a.offset, b.offset);
  ASSERT_EQ(a.index, b.index);  // both sorted by index within a row
}

}  // namespace

TEST(CellSearch, EqualsBruteForceOnRandomPoints) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec2> x(1500);
  for (Vec2& p : x) p = {u(rng), 0.5 * u(rng)};
  for (double radius : {0.01, 0.05, 0.13, 3.0}) expect_same_rows(x, radius);
}

TEST(CellSearch, EqualsBruteForceOnClusteredPoints) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec2> x;
  for (Vec2 c : {Vec2{0, 0}, Vec2{5, 5}, Vec2{-3, 40}})
    for (int k = 0; k < 300; ++k) x.push_back(c + Vec2{0.01 * g(rng), 0.01 * g(rng)});
  // Duplicates and points exactly one radius apart (strict inequality: not neighbours).
  x.push_back(x[0]);
  x.push_back({100.0, 100.0});
  x.push_back({100.25, 100.0});
  expect_same_rows(x, 0.02);
  expect_same_rows(x, 0.25);
  NeighborRows rows;
  sph::neighbors::cell_search(x, 0.25, rows);
  const int last = static_cast<int>(x.size()) - 1;
  EXPECT_EQ(rows.count(last), 0);  // 0.25 apart with radius 0.25
}

TEST(CellSearch, NegativeCoordinatesAndCellEdges) {
  // A lattice whose spacing equals the radius puts every point on a cell edge.
  std::vector<Vec2> x;
  for (int j = -5; j < 5; ++j)
    for (int i = -7; i < 7; ++i) x.push_back({i * 0.1, j * 0.1});
  expect_same_rows(x, 0.1);
  expect_same_rows(x, 0.1000001);  // now the four lattice neighbours are inside
  NeighborRows rows;
  sph::neighbors::cell_search(x, 0.1000001, rows);
  EXPECT_EQ(rows.count(5 * 14 + 7), 4);
}

TEST(CellSearch, EmptyAndSinglePoint) {
  NeighborRows rows;
  sph::neighbors::cell_search(std::vector<Vec2>{}, 0.1, rows);
  EXPECT_EQ(rows.offset, std::vector<int>{0});
  EXPECT_TRUE(rows.index.empty());
  sph::neighbors::cell_search(std::vector<Vec2>{Vec2{3, 4}}, 0.1, rows);
  EXPECT_EQ(rows.offset, (std::vector<int>{0, 0}));
  EXPECT_TRUE(rows.index.empty());
}

TEST(CellSearch, HugeSparseDomainNeedsNoDenseGrid) {
  // 1e6 m apart with radius 0.01 m: a dense grid would have 1e16 cells.
  std::vector<Vec2> x{{0.0, 0.0}, {1.0e6, 1.0e6}};
  NeighborRows rows;
  sph::neighbors::cell_search(x, 0.01, rows);
  EXPECT_EQ(rows.offset, (std::vector<int>{0, 0, 0}));
  // Close pairs at both far ends are still found.
  x = {{0.0, 0.0}, {0.005, 0.0}, {1.0e6, -1.0e6}, {1.0e6 + 0.003, -1.0e6 + 0.004},
       {-1.0e6, 2.0e6}};
  expect_same_rows(x, 0.01);
  sph::neighbors::cell_search(x, 0.01, rows);
  EXPECT_EQ(rows.count(0), 1);
  EXPECT_EQ(rows.count(2), 1);
  EXPECT_EQ(rows.index[rows.offset[2]], 3);
  EXPECT_EQ(rows.count(4), 0);
}

TEST(CellSearch, ThreeDimensionsEqualsBruteForce) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // A compact cloud (the dense grid of cells) at several radii, cells as small as a few
  // particles and as large as the cloud.
  std::vector<Vec3> x(1200);
  for (Vec3& p : x) p = {u(rng), 0.5 * u(rng), 0.25 * u(rng)};
  for (double radius : {0.02, 0.1, 0.27, 3.0}) expect_same_rows(x, radius);
  // A sparse scene: clusters far apart along every axis (the sorted list of occupied cells).
  std::vector<Vec3> y;
  for (Vec3 c : {Vec3{0, 0, 0}, Vec3{50, -20, 3}, Vec3{-7, 400, -900}})
    for (int k = 0; k < 200; ++k) y.push_back(c + Vec3{0.03 * u(rng), 0.03 * u(rng), 0.03 * u(rng)});
  y.push_back(y[5]);                // a duplicate
  y.push_back({1000.0, 1000.0, 1000.0});
  y.push_back({1000.0, 1000.0, 1000.25});  // exactly one radius apart: not neighbours
  expect_same_rows(y, 0.02);
  expect_same_rows(y, 0.25);
  NeighborRows rows;
  sph::neighbors::cell_search(y, 0.25, rows);
  EXPECT_EQ(rows.count(static_cast<int>(y.size()) - 1), 0);
  // A cubic lattice with the radius just above its spacing: six neighbours inside.
  std::vector<Vec3> z;
  for (int k = -3; k < 3; ++k)
    for (int j = -3; j < 3; ++j)
      for (int i = -3; i < 3; ++i) z.push_back({0.1 * i, 0.1 * j, 0.1 * k});
  expect_same_rows(z, 0.1000001);
  sph::neighbors::cell_search(z, 0.1000001, rows);
  const int inner = (3 * 6 + 3) * 6 + 3;  // (0, 0, 0)
  EXPECT_EQ(rows.count(inner), 6);
}

TEST(CellSearch, SerialAndParallelPathsEqualBruteForce) {
  // Below the parallel threshold (or on one thread) rows are made from each pair found once
  // and transposed; past it each thread does so in its block of rows, and finds the pairs
  // across blocks from both sides: all give the brute-force rows, with kept work arrays reused
  // between calls. The points are in random order (most pairs cross blocks), then in cell
  // order as a particle lattice is (few do), and in a sparse scene (the sorted-cell path).
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> x(5000);
  for (Vec2& p : x) p = {u(rng), 0.4 * u(rng)};
  NeighborRows truth;
  sph::neighbors::brute_force_search(x, 0.02, truth);
  sph::neighbors::CellSearchWork<Vec2> work;
#ifdef _OPENMP
  const int saved = omp_get_max_threads();
  std::vector<Vec2> sorted = x;
  std::sort(sorted.begin(), sorted.end(), [](const Vec2& p, const Vec2& q) {
    const int cp = static_cast<int>(p.y / 0.02), cq = static_cast<int>(q.y / 0.02);
    return cp != cq ? cp < cq : p.x < q.x;
  });
  NeighborRows sorted_truth;
  sph::neighbors::brute_force_search(sorted, 0.02, sorted_truth);
  std::vector<Vec2> sparse = x;
  sparse[0] = {1e7, 3e6};   // a dense grid of 0.02 m cells would not fit
  NeighborRows sparse_truth;
  sph::neighbors::brute_force_search(sparse, 0.02, sparse_truth);
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    NeighborRows rows;
    sph::neighbors::cell_search(x, 0.02, rows, work);
    EXPECT_EQ(rows.offset, truth.offset) << threads << " threads";
    EXPECT_EQ(rows.index, truth.index) << threads << " threads";
    sph::neighbors::cell_search(sorted, 0.02, rows, work);
    EXPECT_EQ(rows.offset, sorted_truth.offset) << threads << " threads, sorted";
    EXPECT_EQ(rows.index, sorted_truth.index) << threads << " threads, sorted";
    sph::neighbors::cell_search(sparse, 0.02, rows, work);
    EXPECT_EQ(rows.offset, sparse_truth.offset) << threads << " threads, sparse";
    EXPECT_EQ(rows.index, sparse_truth.index) << threads << " threads, sparse";
  }
  omp_set_num_threads(saved);
#else
  NeighborRows rows;
  sph::neighbors::cell_search(x, 0.02, rows, work);
  EXPECT_EQ(rows.index, truth.index);
#endif
}

// With a skip flag per particle the search leaves out the pairs of two flagged particles:
// the brute-force rows less those pairs, on the dense grid and the sorted-cell path, on one
// to three threads. The flagged particles are a thick slab (whole cells of them, which a
// flagged particle does not scan) and a random sprinkling.
TEST(CellSearch, SkipFlagsLeaveOutFlaggedPairsOnly) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x(4000);
  std::vector<char> flag(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = {0.4 * u(rng), 0.2 * u(rng), 0.3 * u(rng)};
    flag[i] = x[i].z < 0.15 || u(rng) < 0.2;
  }
  std::vector<Vec3> sparse = x;
  sparse[5] = {3e4, 2e4, 1e4};   // the sorted-cell path
  const double radius = 0.03;
  for (const std::vector<Vec3>* pts : {&x, &sparse}) {
    NeighborRows all, truth;
    sph::neighbors::brute_force_search(*pts, radius, all);
    truth.offset.assign(1, 0);
    for (std::size_t i = 0; i + 1 < all.offset.size(); ++i) {
      for (int k = all.offset[i]; k < all.offset[i + 1]; ++k)
        if (!(flag[i] && flag[all.index[k]])) truth.index.push_back(all.index[k]);
      truth.offset.push_back(static_cast<int>(truth.index.size()));
    }
    ASSERT_LT(truth.index.size(), all.index.size() * 3 / 4);   // the skip drops many pairs
    sph::neighbors::CellSearchWork<Vec3> work;
#ifdef _OPENMP
    const int saved = omp_get_max_threads();
    for (int threads : {1, 2, 3}) {
      omp_set_num_threads(threads);
#endif
      NeighborRows rows;
      sph::neighbors::cell_search(*pts, radius, rows, work, flag.data());
      EXPECT_EQ(rows.offset, truth.offset);
      EXPECT_EQ(rows.index, truth.index);
#ifdef _OPENMP
    }
    omp_set_num_threads(saved);
#endif
  }
}
