// GeoTIFF round trip through GDAL: values, no-data, georeference and CRS; refusals.
#include "sph/io/raster_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "sph/core/error.h"
#include "../test_support.h"

namespace g = sph::geometry;

TEST(RasterFile, GeoTiffRoundTripKeepsValuesGeoreferenceAndCrs) {
  sph::test::ScratchDir dir;
  g::Raster r;
  r.cols = 3;
  r.rows = 2;
  r.x0 = 512300.0;
  r.y0 = 4431200.0;
  r.cell_x = 5.0;
  r.cell_y = -5.0;
  r.z = {1.5, 2.5, 3.5, 4.5, std::numeric_limits<double>::quiet_NaN(), 6.25};
  r.crs_wkt = sph::io::crs_from_epsg(32633);
  sph::io::write_raster(dir.file("a.tif"), r);
  const g::Raster b = sph::io::read_raster(dir.file("a.tif"));
  EXPECT_EQ(b.cols, 3);
  EXPECT_EQ(b.rows, 2);
  EXPECT_DOUBLE_EQ(b.x0, r.x0);
  EXPECT_DOUBLE_EQ(b.y0, r.y0);
  EXPECT_DOUBLE_EQ(b.cell_x, 5.0);
  EXPECT_DOUBLE_EQ(b.cell_y, -5.0);
  EXPECT_DOUBLE_EQ(b.value(2, 1), 6.25);
  EXPECT_TRUE(std::isnan(b.value(1, 1)));
  EXPECT_NE(b.crs_wkt.find("UTM zone 33N"), std::string::npos) << b.crs_wkt;
}

TEST(RasterFile, GeographicRastersAndUnreadableFilesAreRefusedNamingTheFile) {
  sph::test::ScratchDir dir;
  g::Raster r;
  r.cols = 2;
  r.rows = 2;
  r.x0 = 14.0;
  r.y0 = 46.0;
  r.cell_x = 0.001;
  r.cell_y = -0.001;
  r.z = {1, 2, 3, 4};
  r.crs_wkt = sph::io::crs_from_epsg(4326);
  sph::io::write_raster(dir.file("deg.tif"), r);
  try {
    sph::io::read_raster(dir.file("deg.tif"));
    FAIL() << "accepted";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("geographic"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("deg.tif"), std::string::npos);
  }
  std::ofstream(dir.file("junk.tif")) << "not a raster\n";
  EXPECT_THROW(sph::io::read_raster(dir.file("junk.tif")), sph::InputError);
  EXPECT_THROW(sph::io::read_raster(dir.file("missing.tif")), sph::InputError);
}
