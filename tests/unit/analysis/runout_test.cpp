// The runout measures on hand-made frames: front, rear, travel along the direction of motion,
// the Fahrboeschung angle, and the 3D hazard maps on a bed raster.
#include "sph/analysis/runout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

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
  const a::Runout r = a::analyse_runout(move, nullptr, 1.0, 1000.0);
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
  const a::HazardMaps h = a::hazard_maps(move, bed, 2000);
  // Cell (0, 0) local, raster (col 0, row 1): 2 m deep at first, 1 m at the end.
  EXPECT_DOUBLE_EQ(h.max_depth.value(0, 1), 2.0);
  EXPECT_DOUBLE_EQ(h.deposit.value(0, 1), 1.0);
  EXPECT_DOUBLE_EQ(h.arrival.value(0, 1), 0.0);
  // Cell (1, 0): reached at t = 2 s at 5 m/s.
  EXPECT_DOUBLE_EQ(h.arrival.value(1, 1), 2.0);
  EXPECT_DOUBLE_EQ(h.max_speed.value(1, 1), 5.0);
  EXPECT_DOUBLE_EQ(h.max_pressure.value(1, 1), 2000 * 25.0);
  EXPECT_TRUE(std::isnan(h.arrival.value(0, 0)));  // never reached
  EXPECT_DOUBLE_EQ(h.max_depth.value(0, 0), 0.0);
}
