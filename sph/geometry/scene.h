#pragma once
// What a scene describes: wall polylines, material contours, tracked points and the run
// parameters (docs/formats.md); in 3D, the width the section is extruded across. io/scene_file reads it from text; discretize turns it into
// particles.
#include <string>
#include <vector>

#include "sph/config/parameters.h"
#include "sph/core/vec2.h"
#include "sph/geometry/polygon.h"
#include "sph/geometry/terrain.h"
#include "sph/geometry/terrain3.h"

namespace sph::geometry {

struct WallSpec {
  std::string name;
  std::vector<Vec2> points;
  bool closed = false;
  int layers = 3;
  int side = 0;                 // +1 left of travel, -1 right, 0 away from the material
  int pnbf = 3;                 // degree-of-freedom flag of its particles
  Vec2 velocity;                // prescribed velocity v0 ...
  double gradient[4] = {0, 0, 0, 0};  // ... plus G x: vx += G[0] x + G[1] y, vy += G[2] x + G[3] y
  std::string gauge;            // force gauge name, empty = none
  int line = 0;
};

struct MaterialSpec {
  int id = 1;
  std::string name;
  Polygon contour;
  Vec2 velocity;                // initial velocity
  // Initial velocity profile added to `velocity` (empty = none); `cantilever X0 L VF C0` is
  // the first bending mode of a plate clamped at x = X0, `axial X0 L V0` the first
  // longitudinal mode of a bar clamped there (geometry/velocity_profile.h).
  std::string profile;
  double profile_args[4] = {0, 0, 0, 0};
  bool release = false;         // a release zone of the terrain (its area is reported)
  double porosity = -1.0;       // soil-water: this soil material's own n [-] (< 0: PORO)
  double permeability = -1.0;   // soil-water: this soil material's own k [m/s] (< 0: PERM)
  int line = 0;
};

struct TrackSpec {
  std::string label;
  bool by_id = false;
  int id = 0;
  Vec2 at;
  int material = 0;   // by point: only particles of this material (0: any); where phases overlap
  int line = 0;
};

struct Scene {
  std::string path;
  std::string title;
  Parameters params;
  double smoothing_ratio = 0.0;  // h / dx when smoothing_length is not given
  int spacing_line = 0;          // the line of 'spacing' (for the size check)
  // 3D (dimension 3): the walls and contours are drawn in the x-z section (points 'x z', z up)
  // and extruded across y from 0 to `width`; `side_walls` closes the two ends y = 0 and
  // y = width with wall layers; `side_walls roller` makes them rollers (pnbf kFixedAcross).
  double width = 0.0;
  bool side_walls = true;
  bool side_wall_rollers = false;
  int width_line = 0;
  // 3D alternative to `width`: `revolve` turns the x-z section about its axis x = 0 (x is the
  // radius), for axisymmetric bodies such as a granular column (geometry/revolve.h).
  bool revolve = false;
  int revolve_line = 0;
  std::vector<WallSpec> walls;
  std::vector<MaterialSpec> materials;
  std::vector<TrackSpec> tracks;
  // A terrain section (2D): its profile, the release zones on it and the bed they leave; the
  // bed is also in `walls` and each release zone in `materials`.
  bool has_terrain = false;
  TerrainSpec terrain;
  std::vector<ReleaseSpec> releases;
  std::vector<Vec2> bed;
  // A 3D terrain (dimension 3): the ground and release rasters; discretize lays it out itself.
  bool has_terrain3 = false;
  Terrain3Spec terrain3;
};

// h / dx when a scene gives neither smoothing_length nor smoothing_ratio (docs/physics.md).
constexpr double kDefaultSmoothingRatio = 1.2;
// A 3D scene's defaults: the Wendland C2 kernel with h = 1.5 dx. The B-spline lattice pairs up
// in 3D at h = 1.2 and 1.5 dx (the tank at rest reaches 10 % of sqrt(g H)), and the Wendland
// kernel needs more neighbours than 1.2 dx gives (docs/validation-3d.md).
constexpr double kDefaultSmoothingRatio3 = 1.5;
constexpr const char* kDefaultKernel3 = "wendland";

}  // namespace sph::geometry
