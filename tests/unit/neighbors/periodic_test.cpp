// The periodic domain along x: nearest images, wrapping, and the periodic search against an
// all-pairs reference of the nearest images.
#include "sph/neighbors/periodic.h"

#include <gtest/gtest.h>

#include <random>

#include "sph/kernels/kernels.h"
#include "sph/neighbors/pair_list.h"
#include "sph/neighbors/verlet_list.h"

using sph::Vec2;
using sph::Vec3;
using sph::neighbors::NeighborRows;
using sph::neighbors::PeriodicX;

namespace {
template <class V>
void brute_force_periodic(const std::vector<V>& x, double radius, const PeriodicX& per,
                          NeighborRows& out) {
  const int n = static_cast<int>(x.size());
  out.offset.assign(n + 1, 0);
  out.index.clear();
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      if (j != i && norm2(per.separation(x[i], x[j])) < radius * radius) out.index.push_back(j);
    out.offset[i + 1] = static_cast<int>(out.index.size());
  }
}
}  // namespace

TEST(Periodic, NearestImageAndWrap) {
  const PeriodicX p{-0.5, 2.0};
  EXPECT_DOUBLE_EQ(p.image(1.5), -0.5);
  EXPECT_DOUBLE_EQ(p.image(-1.2), 0.8);
  EXPECT_DOUBLE_EQ(p.image(0.7), 0.7);
  EXPECT_DOUBLE_EQ(p.wrap(1.6), -0.4);
  EXPECT_DOUBLE_EQ(p.wrap(-0.6), 1.4);
  EXPECT_DOUBLE_EQ(p.wrap(1.5), -0.5);   // the end is the start
  EXPECT_DOUBLE_EQ(p.wrap(0.3), 0.3);
  const PeriodicX off;
  EXPECT_DOUBLE_EQ(off.image(5.0), 5.0);
  EXPECT_DOUBLE_EQ(off.wrap(-7.0), -7.0);
}

TEST(Periodic, SearchEqualsTheNearestImagesOfAllPairs) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const PeriodicX per{0.2, 1.0};
  std::vector<Vec2> x(800);
  for (Vec2& p : x) p = {0.2 + u(rng), 0.3 * u(rng)};
  for (double radius : {0.02, 0.07, 0.3}) {
    NeighborRows a, b;
    sph::neighbors::periodic_cell_search(x, radius, per, a);
    brute_force_periodic(x, radius, per, b);
    EXPECT_EQ(a.offset, b.offset) << radius;
    EXPECT_EQ(a.index, b.index) << radius;
  }
  std::vector<Vec3> y(500);
  for (Vec3& p : y) p = {0.2 + u(rng), 0.2 * u(rng), 0.2 * u(rng)};
  NeighborRows a, b;
  sph::neighbors::periodic_cell_search(y, 0.08, per, a);
  brute_force_periodic(y, 0.08, per, b);
  EXPECT_EQ(a.index, b.index);
  EXPECT_THROW(sph::neighbors::periodic_cell_search(x, 0.6, per, a), std::invalid_argument);
}

TEST(Periodic, PairsAcrossTheEndsSeeTheNearestImage) {
  // Two particles at the two ends of the period are a spacing apart.
  const PeriodicX per{0.0, 1.0};
  std::vector<Vec2> x{{0.01, 0.0}, {0.99, 0.0}, {0.5, 0.0}};
  sph::kernels::Kernel2 kernel;
  sph::kernels::make_kernel("cubic", 0.02, kernel);
  sph::neighbors::VerletList verlet(sph::kernels::support_of(kernel), 0.05);
  verlet.set_periodic(per);
  verlet.update(x);
  sph::neighbors::PairList pairs;
  sph::neighbors::build_pairs(x, verlet.candidates(), kernel, pairs, per);
  ASSERT_EQ(pairs.offset[1] - pairs.offset[0], 1);
  EXPECT_EQ(pairs.j[0], 1);
  EXPECT_NEAR(pairs.rij[0].x, 0.02, 1e-15);
  EXPECT_NEAR(pairs.r[0], 0.02, 1e-15);
  EXPECT_EQ(pairs.offset[3] - pairs.offset[2], 0);
  // A particle that wraps does not count as a displacement of a whole period.
  x[1].x = per.wrap(1.003);   // 0.013 from 0.99, within half the skin
  EXPECT_FALSE(verlet.update(x));
}
