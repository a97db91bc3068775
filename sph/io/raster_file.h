#pragma once
// Elevation rasters through GDAL: GeoTIFF, ESRI ASCII grid (.asc) and every other format GDAL
// reads. Only projected (metric) rasters are taken: a geographic CRS in degrees, a rotated
// grid or a file GDAL cannot open is refused with the file's name and the reason.
#include <string>

#include "sph/geometry/raster.h"

namespace sph::io {

// Band 1 of the file; no-data cells become NaN.
geometry::Raster read_raster(const std::string& path);

// A single-band Float64 GeoTIFF with the raster's georeference and CRS (NaN = no data),
// written to a temporary file and renamed into place.
void write_raster(const std::string& path, const geometry::Raster& r);

// The WKT of a projected CRS given by its EPSG code (e.g. 32633, UTM zone 33N).
std::string crs_from_epsg(int epsg);

}  // namespace sph::io
