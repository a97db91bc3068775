#pragma once
// A 3D terrain from elevation rasters (book ch. 7: landslides over real topography). The
// ground is a height field z(x, y); the failing mass lies between it and a sliding surface
// below (a second elevation raster) or a release thickness (a raster of depths). Particles
// stand in the columns ((i + 1/2) dx, (j + 1/2) dx) of a local frame whose origin is the
// lower-left corner of the region of interest, so that map coordinates of 10^5-10^6 m keep
// their precision, each column a vertical stack at spacing dx that follows the bed z_b (not
// the cubic lattice, whose levels would make the bed a staircase): material at z_b + (k + 1/2)
// dx inside the release, as many as its thickness holds spacings (the rounding remainder
// carried to the next column); wall particles from half a spacing behind the bed along its
// normal down to `layers` spacings of normal depth (the vertical thickness grows as
// 1 / cos(slope)), each with the bed's upward normal and the layer of its normal depth.
#include <string>
#include <vector>

#include "sph/config/parameters.h"
#include "sph/core/vec2.h"
#include "sph/geometry/raster.h"

namespace sph::geometry {

// One release zone: the ground above a sliding surface (a second elevation raster), a
// release thickness (a raster of vertical depths), or a polygon in map coordinates with a
// depth; its particles are material `id`.
struct Release3 {
  int id = 1;
  std::string name;
  int line = 0;
  Raster slip;                // sliding surface (cols == 0: none)
  Raster thickness;           // release thickness [m] (cols == 0: none)
  std::vector<Vec2> polygon;  // or a zone in map coordinates (empty: none) ...
  double depth = 0.0;         // ... this deep [m] (vertical) under the ground
};

struct Terrain3Spec {
  std::string name = "terrain";
  int layers = 3;
  int line = 0;
  Raster ground;              // the pre-failure surface
  bool has_crop = false;
  double crop[4] = {0, 0, 0, 0};  // region of interest: x0 y0 x1 y1 in map coordinates
  std::vector<Release3> releases;  // in scene order; they must not overlap
  std::string source;         // for messages
  bool extruded = false;      // from a profile extruded across the scene's width
};

struct Terrain3Grid {
  // The lattice columns: cell (i, j) centred at map (origin_x + (i + 1/2) dx, origin_y +
  // (j + 1/2) dx), row 0 at the south edge; NaN outside the ground raster.
  double origin_x = 0.0, origin_y = 0.0, dx = 0.0;
  int cols = 0, rows = 0;
  std::vector<double> bed, surface;  // cols * rows, index j * cols + i
  // The input volume of each release (in the order of Terrain3Spec::releases) [m3]: a
  // polygon's area times its depth, or the rasters' own cells inside the region.
  std::vector<double> release_volumes;
  std::string crs_wkt;
};

// discretize_terrain3 (geometry/discretize.h) lays the particles out.

// The grid as a north-up raster (for GeoTIFF output): `values` in the grid's index order.
Raster grid_raster(const Terrain3Grid& g, const std::vector<double>& values,
                   const std::string& name);

}  // namespace sph::geometry
