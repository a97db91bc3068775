// terrain_raster: the terrain profile of a 2D scene (or a release's sliding surface) written as
// a GeoTIFF, the profile along x extruded across y, so that a test terrain needs no data file
// and the raster path of a scene can be checked against its formula (docs/validation-terrain.md).
// The cell centres fall on x = X0 + k * CELL, so the section from (X0, Y) to (X0 + L, Y) samples
// the profile exactly where the raster was written.
#include <cmath>
#include <iostream>

#include "sph/core/cli.h"
#include "sph/core/error.h"
#include "sph/core/parse_number.h"
#include "sph/geometry/terrain.h"
#include "sph/io/raster_file.h"
#include "sph/io/scene_file.h"

namespace {

double number(const sph::cli::Parser& cli, const std::string& key, double fallback) {
  if (!cli.has(key)) return fallback;
  double v = 0;
  if (!sph::parse_double(cli.get(key), v)) throw sph::UsageError(key + ": not a number: " + cli.get(key));
  return v;
}

int body(int argc, char** argv) {
  sph::cli::Parser cli(
      "terrain_raster", "SCENE OUT.tif [--cell C] [--width W] [--epsg N] [--release ID]",
      "Writes the terrain profile of a 2D scene (with --release ID, the bed under release ID:\n"
      "the sliding surface, the terrain elsewhere) as a GeoTIFF: x from the profile's first\n"
      "station, y from 0 to W, cells of C metres, EPSG:N (default 32633, UTM 33N).",
      {{"--cell", "", "C", "cell size [m] (default: the scene's spacing)"},
       {"--width", "", "W", "extent across the section [m] (default 10 cells)"},
       {"--epsg", "", "N", "projected CRS of the raster (default 32633)"},
       {"--release", "", "ID", "write the bed under this release (its sliding surface)"}},
      2);
  if (!cli.parse(argc, argv)) return 0;
  if (cli.positional().size() != 2) cli.problem("expected SCENE and OUT.tif");
  cli.finish();
  const sph::io::Scene sc = sph::io::read_scene(cli.positional()[0]);
  if (!sc.has_terrain) throw sph::InputError({sc.path, 0, "terrain"}, "the scene has no terrain");
  const double cell = number(cli, "--cell", sc.params.spacing);
  const double width = number(cli, "--width", 10 * cell);
  if (!(cell > 0) || !(width > 0)) throw sph::UsageError("--cell and --width must be positive");
  std::vector<sph::Vec2> prof = sc.terrain.profile;
  if (cli.has("--release")) {
    const long id = std::lround(number(cli, "--release", 0));
    std::vector<sph::geometry::ReleaseSpec> rel;
    for (const auto& r : sc.releases)
      if (r.id == id) rel.push_back(r);
    if (rel.empty()) throw sph::UsageError("--release " + std::to_string(id) + ": no such release");
    prof = sph::geometry::bed_profile(sc.terrain, rel, 0.5 * sc.params.spacing, sc.path);
  }
  sph::geometry::Raster r = sph::geometry::extruded_raster(prof, cell, width);
  r.crs_wkt = sph::io::crs_from_epsg(static_cast<int>(std::lround(number(cli, "--epsg", 32633))));
  sph::io::write_raster(cli.positional()[1], r);
  std::cerr << "terrain_raster: " << cli.positional()[1] << ": " << r.cols << " x " << r.rows
            << " cells of " << cell << " m, x " << r.centre_x(0) << " .. " << r.centre_x(r.cols - 1)
            << " (cell centres), y 0 .. " << r.rows * cell << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sph::cli::guarded_main("terrain_raster", body, argc, argv); }
