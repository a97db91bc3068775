// The runout measures on hand-made frames: front, rear, travel along the direction of motion,
// the Fahrboeschung angle, and the 3D hazard maps on a bed raster.
#include "sph/analysis/runout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "../test_support.h"

namespace a = sph::analysis;

TEST(Runout, FrontRearAndFahrboeschungOfATwoFrame2DRun) {
  sph::test::ScratchDir dir;
  // Three material particles and one wall particle; the mass moves 10 m to -x and drops 2 m.
  std::ofstream(dir.file("MOVE.MGF")) << "# test\n"
      "# columns: id pmat x[m] y[m] vx[m/s] vy[m/s] p[Pa] rho[kg/m3]\n"
      "# frame 0 step 0 time 0\n"
      "1 1 0 4 0 0 0 1000\n2 1 1 3 0 0 0 1000\n3 1 2 2 0 0 0 1000\n4 0 5 0 0 0 0 1000\n\n\n"
      "# frame 1 step 10 time 5\n"
      "1 1 -9 2 -3 0 0 1000\n2 1 -10 1 -4 0 0 1000\n3 1 -8 0 0 0 0 1000\n4 0 5 0 0 0 0 1000\n";
  const sph::io::ColumnTable move(dir.file("MOVE.MGF"));
  const a::Runout r = a::analyse_runout(move, nullptr, 1.0, 1000.0, a::DepthMeasure{});
  EXPECT_EQ(r.direction, -1);
  ASSERT_EQ(r.frames.size(), 2u);
  // Front: farthest along -x (x = 0 at first, x = -10 at the end); rear: x = 2, then -8.
  EXPECT_DOUBLE_EQ(r.frames[1].front_x, -10);
  EXPECT_DOUBLE_EQ(r.frames[1].front_travel, 10);
  EXPECT_DOUBLE_EQ(r.frames[1].rear_travel, 10);
  EXPECT_DOUBLE_EQ(r.frames[1].front_speed, 4);
  EXPECT_DOUBLE_EQ(r.runout, 10);
  // The front of the mass (99 % behind it): with three particles, the middle one.
  EXPECT_DOUBLE_EQ(r.frames[1].mass_front_x, -9);
  EXPECT_DOUBLE_EQ(r.mass_runout, 10);
  // Crown: the highest particle at the start (0, 4); the final front tip at (-10, 1).
  EXPECT_DOUBLE_EQ(r.drop, 3);
  EXPECT_DOUBLE_EQ(r.reach, 10);
  EXPECT_NEAR(r.fahrboeschung_deg, std::atan2(3.0, 10.0) * 180 / M_PI, 1e-12);
  EXPECT_NEAR(r.com_drop, 2, 1e-12);
  EXPECT_NEAR(r.com_travel, 10, 1e-12);
}

TEST(Runout, HazardMapsOnTheBedGrid) {
  sph::test::ScratchDir dir;
  // 3D: two particles over a flat bed at z = 0 on a 2 x 2 grid of 1 m cells.
  std::ofstream(dir.file("MOVE.MGF")) << "# test\n"
      "# columns: id pmat x[m] y[m] z[m] vx[m/s] vy[m/s] vz[m/s] p[Pa] rho[kg/m3]\n"
      "# frame 0 step 0 time 0\n1 1 0.5 0.5 0.5 0 0 0 0 2000\n2 1 0.5 0.5 1.5 0 0 0 0 2000\n\n\n"
      "# frame 1 step 1 time 2\n1 1 1.5 0.5 0.5 3 0 4 0 2000\n2 1 0.5 0.5 0.5 0 0 0 0 2000\n";
  const sph::io::ColumnTable move(dir.file("MOVE.MGF"));
  sph::geometry::Raster bed;
  bed.cols = 2;
  bed.rows = 2;
  bed.x0 = 100;
  bed.y0 = 202;  // the north edge: grid row 0 of the local frame is raster row 1
  bed.cell_x = 1;
  bed.cell_y = -1;
  bed.z = {0, 0, 0, 0};
  // Particles of 1 m^3 at the cells' centres: both measures read the same.
  for (const auto kind : {a::DepthMeasure::Kind::Volume, a::DepthMeasure::Kind::Surface}) {
    const a::HazardMaps h = a::hazard_maps(move, bed, 2000, {kind, 1.0});
    // Cell (0, 0) local, raster (col 0, row 1): 2 m deep at first, 1 m at the end.
    EXPECT_DOUBLE_EQ(h.max_depth.value(0, 1), 2.0);
    EXPECT_DOUBLE_EQ(h.deposit.value(0, 1), 1.0);
    EXPECT_DOUBLE_EQ(h.arrival.value(0, 1), 0.0);
    // Cell (1, 0): reached at t = 2 s at 5 m/s.
    EXPECT_DOUBLE_EQ(h.arrival.value(1, 1), 2.0);
    EXPECT_DOUBLE_EQ(h.max_depth.value(1, 1), 1.0);
    EXPECT_DOUBLE_EQ(h.max_speed.value(1, 1), 5.0);
    EXPECT_DOUBLE_EQ(h.max_pressure.value(1, 1), 2000 * 25.0);
    EXPECT_TRUE(std::isnan(h.arrival.value(0, 0)));  // never reached
    EXPECT_DOUBLE_EQ(h.max_depth.value(0, 0), 0.0);
  }
}

namespace {

// A layer two particles thick (normal to the bed) lying on a plane bed z = -tan(theta) x, on
// the particles' own lattice along the slope: spacing dx along the slope, across it (3D: along
// y) and along its normal. Its vertical thickness is 2 dx / cos(theta). With `holes`, every
// other particle of the lower layer is left out (a layer with voids under its top).
std::string layer_on_slope(double theta, double dx, int along, int across, bool three,
                           bool holes = false) {
  std::ostringstream os;
  os << "# test\n# columns: id pmat x[m] " << (three ? "y[m] z[m] vx[m/s] vy[m/s] vz[m/s]" : "y[m] vx[m/s] vy[m/s]")
     << " p[Pa] rho[kg/m3]\n# frame 0 step 0 time 0\n";
  const double c = std::cos(theta), s = std::sin(theta);
  int id = 0;
  for (int k = 0; k < along; ++k)
    for (int m = 0; m < across; ++m)
      for (int l = 0; l < 2; ++l) {
        if (holes && l == 0 && (k + m) % 2) continue;
        const double t = (k + 0.5) * dx, n = (l + 0.5) * dx;
        const double x = t * c + n * s, z = -t * s + n * c;
        os << ++id << " 1 " << x << " ";
        if (three) os << (m + 0.5) * dx << " " << z << " 0 0 0";
        else os << z << " 0 0";
        os << " 0 2000\n";
      }
  return os.str();
}

}  // namespace

TEST(Runout, TheVolumeDepthReadsALayerOnASlopeAtItsThickness) {
  // 40 deg, the slope of the source areas of the 3D landslide scenes.
  const double theta = 40 * M_PI / 180, dx = 1.0, vertical = 2 * dx / std::cos(theta);
  const int along = 40, across = 12;
  sph::test::ScratchDir dir;
  std::ofstream(dir.file("MOVE.MGF")) << layer_on_slope(theta, dx, along, across, true);
  const sph::io::ColumnTable move(dir.file("MOVE.MGF"));
  // The bed on a grid of 1 m cells, cell centres at (i + 1/2, j + 1/2), one cell of margin.
  sph::geometry::Raster bed;
  bed.cols = 34;
  bed.rows = across;
  bed.x0 = 0;
  bed.y0 = across;
  bed.cell_x = 1;
  bed.cell_y = -1;
  for (int r = 0; r < bed.rows; ++r)
    for (int c = 0; c < bed.cols; ++c) bed.z.push_back(-std::tan(theta) * (c + 0.5));
  const double particles = 2.0 * along * across;
  auto volume = [&](const sph::geometry::Raster& d) {
    double v = 0;
    for (double z : d.z) v += z;
    return v;  // cells of 1 m^2
  };
  // The middle of the layer, away from its ends (x from 5 to 25 m), where a column of the grid
  // meets the whole thickness: each cell within 10 % (the lattice's particles fall on the
  // cells unevenly, 0.77 m apart along x in each row), their mean within 1 %.
  auto middle = [&](const sph::geometry::Raster& d, double& lo, double& hi) {
    lo = 1e300;
    hi = -1e300;
    double sum = 0;
    int n = 0;
    for (int r = 1; r < bed.rows - 1; ++r)
      for (int c = 5; c < 25; ++c) {
        lo = std::min(lo, d.value(c, r));
        hi = std::max(hi, d.value(c, r));
        sum += d.value(c, r);
        ++n;
      }
    return sum / n;
  };
  const a::HazardMaps v = a::hazard_maps(move, bed, 2000, {a::DepthMeasure::Kind::Volume, dx * dx * dx});
  EXPECT_NEAR(volume(v.deposit), particles * dx * dx * dx, 1e-9 * particles);
  double lo, hi;
  EXPECT_NEAR(middle(v.deposit, lo, hi), vertical, 0.01 * vertical);
  EXPECT_NEAR(lo, vertical, 0.1 * vertical);
  EXPECT_NEAR(hi, vertical, 0.1 * vertical);
  // The surface measure reads the same layer whole (its mean within 3 %), but it counts the
  // voids under the top: with half the lower layer gone it reads the same, where the volume
  // measure reads three quarters.
  const a::HazardMaps s = a::hazard_maps(move, bed, 2000, {a::DepthMeasure::Kind::Surface, 0.0});
  EXPECT_NEAR(middle(s.deposit, lo, hi), vertical, 0.03 * vertical);
  sph::test::ScratchDir dir3;
  std::ofstream(dir3.file("MOVE.MGF")) << layer_on_slope(theta, dx, along, across, true, true);
  const sph::io::ColumnTable holed(dir3.file("MOVE.MGF"));
  const a::HazardMaps vh = a::hazard_maps(holed, bed, 2000, {a::DepthMeasure::Kind::Volume, dx * dx * dx});
  const a::HazardMaps sh = a::hazard_maps(holed, bed, 2000, {a::DepthMeasure::Kind::Surface, 0.0});
  EXPECT_NEAR(middle(vh.deposit, lo, hi), 0.75 * vertical, 0.01 * vertical);
  EXPECT_NEAR(middle(sh.deposit, lo, hi), vertical, 0.03 * vertical);

  // 2D: the same layer along a section (TERRAIN.DAT over the same bed).
  sph::test::ScratchDir dir2;
  std::ofstream(dir2.file("MOVE.MGF")) << layer_on_slope(theta, dx, along, 1, false);
  {
    std::ofstream t(dir2.file("TERRAIN.DAT"));
    t << "# columns: x[m] bed[m] surface[m] release[m]\n";
    for (int c = 0; c <= 34; ++c) t << c << " " << -std::tan(theta) * c << " " << -std::tan(theta) * c << " 0\n";
  }
  const sph::io::ColumnTable move2(dir2.file("MOVE.MGF")), terrain(dir2.file("TERRAIN.DAT"));
  const a::Runout r = a::analyse_runout(move2, &terrain, dx, 2000, {a::DepthMeasure::Kind::Volume, dx * dx});
  double area = 0, sum = 0, lo2 = 1e300, hi2 = -1e300;
  for (std::size_t b = 0; b < r.section.size(); ++b) {
    area += r.section[b].final_depth * dx;
    if (b >= 5 && b < 25) {
      lo2 = std::min(lo2, r.section[b].final_depth);
      hi2 = std::max(hi2, r.section[b].final_depth);
      sum += r.section[b].final_depth / 20;
    }
  }
  EXPECT_NEAR(area, 2.0 * along * dx * dx, 1e-9 * along);
  EXPECT_NEAR(sum, vertical, 0.01 * vertical);
  EXPECT_NEAR(lo2, vertical, 0.1 * vertical);
  EXPECT_NEAR(hi2, vertical, 0.1 * vertical);
}
