// Verlet list with skin: no missed pair while every particle moved less than skin/2 since the
// build, a rebuild as soon as one moved more.
#include "sph/neighbors/verlet_list.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using sph::Vec2;
using sph::neighbors::NeighborRows;

namespace {

bool has(const NeighborRows& rows, int i, int j) {
  return std::binary_search(rows.index.begin() + rows.offset[i],
                            rows.index.begin() + rows.offset[i + 1], j);
}

// Every pair closer than radius now is a candidate.
void expect_no_missed_pair(const std::vector<Vec2>& x, const sph::neighbors::VerletList& vl) {
  NeighborRows truth;
  sph::neighbors::brute_force_search(x, vl.radius(), truth);
  for (int i = 0; i + 1 < static_cast<int>(truth.offset.size()); ++i)
    for (int k = truth.offset[i]; k < truth.offset[i + 1]; ++k)
      ASSERT_TRUE(has(vl.candidates(), i, truth.index[k]))
          << "pair " << i << "-" << truth.index[k] << " missed";
}

}  // namespace

TEST(VerletList, NoMissedPairWhileMovesStayBelowHalfSkin) {
  const double radius = 0.024, skin = 0.006;
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> x(800);
  for (Vec2& p : x) p = {0.4 * u(rng), 0.4 * u(rng)};
  sph::neighbors::VerletList vl(radius, skin);
  EXPECT_TRUE(vl.update(x));
  EXPECT_EQ(vl.builds(), 1);
  std::vector<Vec2> at_build = x;
  // Random walks; each particle heads in its own direction so that relative motion is large.
  std::vector<Vec2> dir(x.size());
  for (Vec2& d : dir) {
    const double a = 2 * 3.14159265358979 * u(rng);
    d = {std::cos(a), std::sin(a)};
  }
  long expected_builds = 1;
  for (int step = 0; step < 60; ++step) {
    double worst = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i] += dir[i] * (0.0004 * (0.5 + u(rng)));
      worst = std::max(worst, sph::norm(x[i] - at_build[i]));
    }
    const bool expect_rebuild = worst > 0.5 * skin;
    const bool rebuilt = vl.update(x);
    EXPECT_EQ(rebuilt, expect_rebuild) << "step " << step << " worst " << worst;
    if (rebuilt) {
      at_build = x;
      ++expected_builds;
    }
    expect_no_missed_pair(x, vl);
  }
  EXPECT_EQ(vl.builds(), expected_builds);
  EXPECT_GT(vl.builds(), 3);   // the walk went far enough to need rebuilds
  EXPECT_LT(vl.builds(), 30);  // and the skin saved most of them
}

TEST(VerletList, RebuildsAfterLargeMoveCountChangeAndInvalidate) {
  sph::neighbors::VerletList vl(0.1, 0.02);
  std::vector<Vec2> x{{0, 0}, {0.5, 0}};
  EXPECT_TRUE(vl.update(x));
  EXPECT_FALSE(vl.update(x));
  x[1].x -= 0.0099;  // below skin / 2
  EXPECT_FALSE(vl.update(x));
  x[1].x -= 0.0002;  // 0.0101 in total since the build
  EXPECT_TRUE(vl.update(x));
  // One particle jumps next to the other: found at once.
  x[1] = {0.05, 0.0};
  EXPECT_TRUE(vl.update(x));
  EXPECT_TRUE(has(vl.candidates(), 0, 1));
  x.push_back({0.0, 0.05});
  EXPECT_TRUE(vl.update(x));
  EXPECT_EQ(vl.candidates().count(0), 2);
  vl.invalidate();
  EXPECT_TRUE(vl.update(x));
  EXPECT_EQ(vl.builds(), 5);
}

// Skip::Idle: a wall lattice under a moving block. Only the pairs of two walls beyond the
// block's reach are dropped; every pair closer than the radius that touches the block or a
// wall near it stays a candidate while the block moves less than skin/2.
TEST(VerletList, IdleSkipDropsOnlyPairsOfWallsBeyondTheMaterial) {
  const double dx = 0.01, radius = 0.024, skin = 0.005;
  std::vector<Vec2> x;
  std::vector<char> wall;
  for (int a = 0; a < 100; ++a)
    for (int b = 0; b < 3; ++b) {
      x.push_back({a * dx, -b * dx});
      wall.push_back(1);
    }
  for (int a = 0; a < 10; ++a)
    for (int b = 0; b < 5; ++b) {
      x.push_back({0.2 + a * dx, (b + 1) * dx});
      wall.push_back(0);
    }
  const int n = static_cast<int>(x.size());
  sph::neighbors::VerletList vl(radius, skin);
  using Skip = sph::neighbors::VerletList::Skip;
  for (int move = 0; move < 2; ++move) {
    // The second time the block has moved 0.4 skin along the bed: no rebuild.
    EXPECT_EQ(vl.update(x, &wall, Skip::Idle), move == 0);
    const std::vector<char>& idle = vl.idle();
    NeighborRows truth, wide;
    sph::neighbors::brute_force_search(x, radius, truth);
    sph::neighbors::brute_force_search(x, radius + skin, wide);
    int idle_count = 0;
    for (int i = 0; i < n; ++i) {
      if (move == 0) {
        bool near = false;
        for (int k = wide.offset[i]; k < wide.offset[i + 1]; ++k) near = near || !wall[wide.index[k]];
        EXPECT_EQ(idle[i] != 0, wall[i] && !near) << "particle " << i;
      }
      idle_count += idle[i];
      for (int k = truth.offset[i]; k < truth.offset[i + 1]; ++k) {
        const int j = truth.index[k];
        if (idle[i] && idle[j]) {
          EXPECT_FALSE(has(vl.candidates(), i, j)) << i << "-" << j;
          EXPECT_TRUE(wall[i] && wall[j]);
        } else {
          ASSERT_TRUE(has(vl.candidates(), i, j)) << "pair " << i << "-" << j << " missed";
        }
      }
      if (idle[i]) {   // an idle wall has no material within the radius
        for (int k = truth.offset[i]; k < truth.offset[i + 1]; ++k) EXPECT_TRUE(wall[truth.index[k]]);
      }
    }
    EXPECT_GT(idle_count, 200);   // most of the bed
    EXPECT_LT(idle_count, 300);
    for (int i = 300; i < n; ++i) x[i].x += 0.4 * skin;
  }
}

// Where most particles are skipped the list finds its rows by a search that leaves the pairs
// out (VerletListOf::update); elsewhere by the whole search and a filter. The two give the
// same rows and idle flags: the first build takes the second way, a rebuild at the same
// positions the first.
TEST(VerletList, SearchThenFilterAndTheSkippingSearchGiveTheSameRows) {
  const double dx = 0.01, radius = 0.024, skin = 0.005;
  std::vector<sph::Vec3> x;
  std::vector<char> wall;
  for (int a = 0; a < 40; ++a)
    for (int b = 0; b < 12; ++b)
      for (int c = 0; c < 3; ++c) {
        x.push_back({a * dx, b * dx, -c * dx});
        wall.push_back(1);
      }
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b)
      for (int c = 0; c < 4; ++c) {
        x.push_back({0.1 + a * dx, 0.03 + b * dx, (c + 1) * dx});
        wall.push_back(0);
      }
  using Skip = sph::neighbors::VerletList3::Skip;
  for (Skip mode : {Skip::Flagged, Skip::Idle}) {
    sph::neighbors::VerletList3 vl(radius, skin);
    ASSERT_TRUE(vl.update(x, &wall, mode));
    const NeighborRows first = vl.candidates();
    const std::vector<char> idle = vl.idle();
    vl.invalidate();
    ASSERT_TRUE(vl.update(x, &wall, mode));
    EXPECT_EQ(vl.candidates().offset, first.offset);
    EXPECT_EQ(vl.candidates().index, first.index);
    EXPECT_EQ(vl.idle(), idle);
    if (mode == Skip::Idle) {
      long n_idle = 0;
      for (char f : idle) n_idle += f;
      EXPECT_GT(n_idle, static_cast<long>(x.size()) / 2);   // the skipping search did run
    }
  }
}
