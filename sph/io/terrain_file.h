#pragma once
// TERRAIN.DAT, written by discretize for a scene with a terrain (docs/formats.md):
//   # columns: x[m] bed[m] surface[m] release[m]
// at every vertex of the terrain and of its sliding surfaces: the bed the material moves on,
// the pre-failure ground surface and the release thickness between them (vertical). The
// runout tool reads it for the deposit and flow depth along the section.
#include <string>

#include "sph/geometry/scene.h"

namespace sph::io {

void write_terrain_profile(const std::string& path, const geometry::Scene& scene,
                           const std::string& provenance);

}  // namespace sph::io
