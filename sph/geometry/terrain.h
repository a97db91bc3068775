#pragma once
// A 2D terrain section and its release zones (book ch. 5 and 7): the ground is a profile of
// (station x, elevation z) points, stations increasing; a release zone is the ground between
// the pre-failure profile above and a sliding surface below, which starts and ends on the
// profile. discretize lays the bed (the profile, with each sliding surface in place of the
// ground it releases) as wall layers below the line and fills each release zone with
// material particles (docs/formats.md, "Terrain").
#include <string>
#include <vector>

#include "sph/core/vec2.h"
#include "sph/geometry/polygon.h"
#include "sph/geometry/raster.h"

namespace sph::geometry {

struct TerrainSpec {
  std::string name = "terrain";
  std::vector<Vec2> profile;   // (x, z), x strictly increasing
  int layers = 3;
  std::string gauge;
  std::string source;          // where the profile came from, for messages and TERRAIN.DAT
  int line = 0;
};

struct ReleaseSpec {
  int id = 1;
  std::string name;
  std::vector<Vec2> surface;   // the sliding surface (x, z), x strictly increasing
  int line = 0;
};

// Elevation of a profile at station x (linear between vertices); NaN outside its range.
double profile_elevation(const std::vector<Vec2>& profile, double x);

// Throws InputError({file, line, what}) unless the stations increase strictly.
void check_profile(const std::vector<Vec2>& profile, const std::string& file, int line,
                   const std::string& what);

// The material contour of a release zone: the sliding surface from left to right, then the
// profile back above it. The surface's ends are moved onto the profile when they lie within
// `snap` metres of it. Throws InputError naming the release's line when the surface leaves the
// profile's range, lies above it, or does not start and end on it.
Polygon release_contour(const TerrainSpec& t, const ReleaseSpec& r, double snap,
                        const std::string& file);

// The ground the material moves on: the profile, with each sliding surface in place of the
// profile between its ends (the releases must not overlap).
std::vector<Vec2> bed_profile(const TerrainSpec& t, const std::vector<ReleaseSpec>& releases,
                              double snap, const std::string& file);

// The release zones where a sliding surface sampled along the section (NaN where it has no
// data) lies more than `tol` below the profile: one zone per stretch, each starting and ending
// on the profile. Throws naming `file` when the surface lies above the profile or has no data
// inside a zone.
std::vector<ReleaseSpec> releases_below(const std::vector<Vec2>& profile,
                                        const std::vector<Vec2>& surface, double tol, int id,
                                        const std::string& name, int line,
                                        const std::string& file);

// A profile (x, z) extruded across y as a north-up height field: cell centres at x = x_first +
// k * cell up to the profile's last station, rows from y = 0 to y = width (at least two), the
// elevation of the profile at each centre. A 3D test terrain without a data file, and the
// raster tools/terrain_raster writes (docs/validation-terrain.md).
Raster extruded_raster(const std::vector<Vec2>& profile, double cell, double width);

}  // namespace sph::geometry
