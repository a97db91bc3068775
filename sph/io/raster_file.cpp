#include "sph/io/raster_file.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <boost/filesystem.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <unistd.h>

#include "sph/core/error.h"

namespace sph::io {

namespace {

void init_gdal() {
  static std::once_flag once;
  std::call_once(once, [] {
    GDALAllRegister();
    CPLSetErrorHandler(CPLQuietErrorHandler);  // errors are reported through InputError
  });
}

std::string gdal_message() {
  const char* m = CPLGetLastErrorMsg();
  return m && *m ? std::string(": ") + m : std::string();
}

struct Dataset {
  GDALDatasetH h = nullptr;
  ~Dataset() { if (h) GDALClose(h); }
};

}  // namespace

std::string crs_from_epsg(int epsg) {
  init_gdal();
  OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
  std::string wkt;
  if (OSRImportFromEPSG(srs, epsg) == OGRERR_NONE) {
    char* text = nullptr;
    if (OSRExportToWkt(srs, &text) == OGRERR_NONE && text) wkt = text;
    CPLFree(text);
  }
  OSRDestroySpatialReference(srs);
  if (wkt.empty())
    throw InputError({"EPSG:" + std::to_string(epsg), 0, "crs"}, "unknown EPSG code");
  return wkt;
}

geometry::Raster read_raster(const std::string& path) {
  init_gdal();
  CPLErrorReset();
  Dataset ds;
  ds.h = GDALOpen(path.c_str(), GA_ReadOnly);
  if (!ds.h) {
    const bool exists = boost::filesystem::exists(path);
    throw InputError({path, 0, "raster"}, exists ? "GDAL cannot read it as a raster" + gdal_message()
                                                 : std::string("no such file"));
  }
  geometry::Raster r;
  r.path = path;
  r.cols = GDALGetRasterXSize(ds.h);
  r.rows = GDALGetRasterYSize(ds.h);
  if (GDALGetRasterCount(ds.h) < 1 || r.cols < 2 || r.rows < 1)
    throw InputError({path, 0, "raster"}, "holds no band of at least 2 x 1 cells");
  double gt[6];
  if (GDALGetGeoTransform(ds.h, gt) != CE_None)
    throw InputError({path, 0, "georeference"},
                     "has no georeference (no geotransform): the cell size in metres is unknown");
  if (gt[2] != 0.0 || gt[4] != 0.0)
    throw InputError({path, 0, "georeference"}, "is a rotated grid; warp it north-up first "
                                                "(gdalwarp)");
  r.x0 = gt[0];
  r.cell_x = gt[1];
  r.y0 = gt[3];
  r.cell_y = gt[5];
  if (!(r.cell_x > 0) || r.cell_y == 0)
    throw InputError({path, 0, "georeference"}, "has a cell size of zero or a negative width");
  if (const char* wkt = GDALGetProjectionRef(ds.h)) r.crs_wkt = wkt;
  if (!r.crs_wkt.empty()) {
    OGRSpatialReferenceH srs = OSRNewSpatialReference(r.crs_wkt.c_str());
    const bool geographic = srs && OSRIsGeographic(srs);
    double to_metre = 1.0;
    if (srs && OSRIsProjected(srs)) to_metre = OSRGetLinearUnits(srs, nullptr);
    if (srs) OSRDestroySpatialReference(srs);
    if (geographic)
      throw InputError({path, 0, "crs"},
                       "is in geographic coordinates (degrees); reproject it to a metric CRS, "
                       "e.g. gdalwarp -t_srs EPSG:326NN (UTM)");
    if (std::abs(to_metre - 1.0) > 1e-9)
      throw InputError({path, 0, "crs"}, "has linear units of " + std::to_string(to_metre) +
                                             " m; reproject it to a CRS in metres");
  }
  GDALRasterBandH band = GDALGetRasterBand(ds.h, 1);
  int has_nodata = 0;
  const double nodata = GDALGetRasterNoDataValue(band, &has_nodata);
  r.z.resize(static_cast<std::size_t>(r.cols) * r.rows);
  if (GDALRasterIO(band, GF_Read, 0, 0, r.cols, r.rows, r.z.data(), r.cols, r.rows, GDT_Float64,
                   0, 0) != CE_None)
    throw InputError({path, 0, "raster"}, "cannot read its cells" + gdal_message());
  for (double& v : r.z)
    if ((has_nodata && (v == nodata || (std::isnan(nodata) && std::isnan(v)))) || !std::isfinite(v))
      v = std::numeric_limits<double>::quiet_NaN();
  return r;
}

void write_raster(const std::string& path, const geometry::Raster& r) {
  init_gdal();
  CPLErrorReset();
  GDALDriverH drv = GDALGetDriverByName("GTiff");
  if (!drv) throw InputError({path, 0, "raster"}, "this GDAL has no GeoTIFF driver");
  const std::string temp = path + ".tmp." + std::to_string(::getpid()) + ".tif";
  {
    Dataset ds;
    ds.h = GDALCreate(drv, temp.c_str(), r.cols, r.rows, 1, GDT_Float64, nullptr);
    if (!ds.h) throw InputError({path, 0, "raster"}, "cannot create it" + gdal_message());
    double gt[6] = {r.x0, r.cell_x, 0.0, r.y0, 0.0, r.cell_y};
    GDALSetGeoTransform(ds.h, gt);
    if (!r.crs_wkt.empty()) GDALSetProjection(ds.h, r.crs_wkt.c_str());
    GDALRasterBandH band = GDALGetRasterBand(ds.h, 1);
    GDALSetRasterNoDataValue(band, std::numeric_limits<double>::quiet_NaN());
    std::vector<double> z = r.z;
    if (GDALRasterIO(band, GF_Write, 0, 0, r.cols, r.rows, z.data(), r.cols, r.rows, GDT_Float64,
                     0, 0) != CE_None) {
      GDALClose(ds.h);
      ds.h = nullptr;
      boost::filesystem::remove(temp);
      throw InputError({path, 0, "raster"}, "cannot write its cells" + gdal_message());
    }
  }
  boost::system::error_code ec;
  boost::filesystem::rename(temp, path, ec);
  if (ec) {
    boost::filesystem::remove(temp);
    throw InputError({path, 0, "raster"}, "cannot move the finished raster into place: " + ec.message());
  }
}

}  // namespace sph::io
