#pragma once
// A digital elevation model on a regular grid, north up (the GeoTIFF / ESRI ASCII layout that
// io/raster_file reads and writes), and what the scene takes from it: elevations between the
// cell centres and a section line through it (book ch. 5, 7: the 2D section of a slope).
#include <string>
#include <vector>

#include "sph/core/vec2.h"

namespace sph::geometry {

struct Raster {
  std::string path;          // for messages
  int cols = 0, rows = 0;
  double x0 = 0.0, y0 = 0.0;  // map coordinates of the top-left corner of the top-left cell [m]
  double cell_x = 1.0;        // cell width [m] (> 0)
  double cell_y = -1.0;       // cell height [m] (< 0: rows run from north to south)
  std::vector<double> z;     // rows * cols values, row 0 at the top; NaN where no data
  std::string crs_wkt;       // the coordinate reference system (empty: none given)
  double value(int col, int row) const { return z[static_cast<std::size_t>(row) * cols + col]; }
  // Map coordinates of a cell centre.
  double centre_x(int col) const { return x0 + (col + 0.5) * cell_x; }
  double centre_y(int row) const { return y0 + (row + 0.5) * cell_y; }
};

// Elevation at map point (x, y), bilinear between the four nearest cell centres; NaN outside
// the centres' hull or where one of the four holds no data.
double sample(const Raster& r, double x, double y);

// The profile along the section line from (x0, y0) to (x1, y1): points (station, elevation),
// station 0 at (x0, y0), sampled every `every` metres (and at the end), collinear samples
// dropped. Throws InputError naming the raster when the line leaves it or crosses no-data.
std::vector<Vec2> section_profile(const Raster& r, Vec2 from, Vec2 to, double every);

// The same samples with NaN where the line leaves the raster or meets no data (a sliding
// surface raster holds data only under its release zone).
std::vector<Vec2> section_samples(const Raster& r, Vec2 from, Vec2 to, double every);

// Drops interior vertices that lie on the line through their neighbours (within `tol` m).
std::vector<Vec2> drop_collinear(const std::vector<Vec2>& pts, double tol);

}  // namespace sph::geometry
