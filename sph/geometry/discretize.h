#pragma once
// Scene -> particles: what the `discretize` tool does (book 3.2.2, "Discretize").
#include <string>
#include <vector>

#include "sph/geometry/scene.h"
#include "sph/particles/particle_set.h"

namespace sph::geometry {

template <int D>
struct DiscretizationOf {
  ParticleSetOf<D> particles;      // geometry fields only (1.dat)
  Parameters params;           // with particle count, tracked ids and gauges (2.dat)
  std::vector<std::pair<int, int>> material_counts;  // (material id, particles)
  int boundary_count = 0;
};
using Discretization = DiscretizationOf<2>;
using Discretization3 = DiscretizationOf<3>;

// Fills the contours, lays the boundary layers, numbers the particles (material particles
// top to bottom and left to right, then the boundary) and resolves tracked points. Throws
// InputError naming the scene line for overlapping or stray particles.
Discretization discretize(const Scene& scene);

// The track of a `track id N` line (ts.by_id) in a set of n particles; throws InputError
// naming the scene line when no particle has that id.
Track track_by_id(const std::string& scene_path, const TrackSpec& ts, int n);

// A 3D terrain (geometry/terrain3.h): the particles and the grid of columns (bed and ground
// surface per column, the release volume of the rasters). Throws InputError naming the raster
// or the scene line: no overlap of the region with the ground raster, a sliding surface above
// the ground, no-data inside the release, no release.
// A track by map point follows the material particle nearest it in plan (the highest of a
// column).
Discretization3 discretize_terrain3(const Terrain3Spec& t, const Parameters& params,
                                    const std::vector<TrackSpec>& tracks,
                                    const std::string& scene_path, Terrain3Grid& grid);

}  // namespace sph::geometry
