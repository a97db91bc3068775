// The 3D terrain's particle columns: on a plane slope the bed is the same in every column (no
// staircase), the wall line of every top wall particle is the bed, and the release keeps its
// volume row by row.
#include "sph/geometry/terrain3.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "sph/geometry/discretize.h"
#include "sph/physics/wall_geometry.h"

namespace g = sph::geometry;

namespace {
constexpr double kDx = 0.02;
constexpr int kCols = 40, kRows = 6;
const double kTan = std::tan(15.0 * std::acos(-1.0) / 180.0);

// A raster on the columns' grid (cell = spacing, north up): value(x) at each cell centre.
template <class F>
g::Raster grid(F value) {
  g::Raster r;
  r.path = "plane.tif";
  r.cols = kCols;
  r.rows = kRows;
  r.x0 = 0.0;
  r.y0 = kRows * kDx;
  r.cell_x = kDx;
  r.cell_y = -kDx;
  r.z.resize(static_cast<std::size_t>(kCols) * kRows);
  for (int row = 0; row < kRows; ++row)
    for (int col = 0; col < kCols; ++col) r.z[static_cast<std::size_t>(row) * kCols + col] = value(r.centre_x(col));
  return r;
}
double ground(double x) { return 1.0 - kTan * x; }

// A 15 deg plane with a release of uniform thickness 5.18 spacings over x = 0.2 .. 0.4 m.
sph::geometry::Discretization3 slope(g::Terrain3Grid& out) {
  g::Terrain3Spec t;
  t.ground = grid(ground);
  g::Release3 r;
  r.thickness = grid([](double x) { return x > 0.2 && x < 0.4 ? 5.18 * kDx : 0.0; });
  t.releases.push_back(r);
  sph::Parameters p;
  p.spacing = kDx;
  return g::discretize_terrain3(t, p, {}, "slope.txt", out);
}
}  // namespace

TEST(Terrain3, TopWallParticlesImplyTheBedInEveryColumn) {
  g::Terrain3Grid grid3;
  const auto d = slope(grid3);
  const auto& s = d.particles;
  int top = 0;
  for (int i = 0; i < s.size(); ++i) {
    if (s.pmat[i] != 0 || s.layer[i] != 0) continue;
    // The wall line of a layer-0 particle lies (1/2) dx in front of it along its normal
    // (physics/wall_geometry.h); on the plane it must be the bed itself.
    const sph::Vec3 line = s.x[i] + s.normal[i] * sph::physics::wall_depth(s, i, kDx);
    const double bed = ground(line.x + grid3.origin_x);
    // Under the release and next to it the bed is the sliding surface and its step.
    const double column_x = s.x[i].x + grid3.origin_x;
    if (column_x > 0.2 - kDx && column_x < 0.4 + kDx) continue;
    EXPECT_NEAR(line.z, bed, 1e-9) << "particle " << i << " at x " << s.x[i].x;
    ++top;
  }
  // One in every column away from the release (central differences exact on the plane).
  EXPECT_EQ(top, (kCols - 12) * kRows);
}

TEST(Terrain3, MaterialStandsOnTheBedAndKeepsTheReleaseVolume) {
  g::Terrain3Grid grid3;
  const auto d = slope(grid3);
  const auto& s = d.particles;
  std::map<int, double> lowest;   // column -> lowest material z
  std::map<int, std::map<int, int>> count;   // row -> column -> particles
  for (int i = 0; i < s.size(); ++i) {
    if (s.pmat[i] == 0) continue;
    const int col = static_cast<int>(std::floor(s.x[i].x / kDx));
    ++count[static_cast<int>(std::floor(s.x[i].y / kDx))][col];
    auto it = lowest.find(col);
    if (it == lowest.end() || s.x[i].z < it->second) lowest[col] = s.x[i].z;
  }
  // Each row: 10 columns of 5.18 spacings, 51.8 particles, the rounding carried along the
  // row; the terrain is the same in every row, so are the rows (a block symmetric across the
  // slope stays so: with the remainder carried from row to row it drifted sideways).
  ASSERT_EQ(count.size(), static_cast<std::size_t>(kRows));
  for (const auto& [row, cols] : count) {
    int n = 0;
    for (const auto& c : cols) n += c.second;
    EXPECT_NEAR(n, 10 * 5.18, 0.5) << "row " << row;
    EXPECT_EQ(cols, count.begin()->second) << "row " << row;
  }
  ASSERT_EQ(lowest.size(), 10u);
  for (const auto& [col, z] : lowest) {
    const double x = (col + 0.5) * kDx + grid3.origin_x;
    const double bed = ground(x) - 5.18 * kDx;
    EXPECT_NEAR(z, bed + 0.5 * kDx, 1e-9) << "column " << col;
  }
}
