#pragma once
// The scene file: a human-editable description of boundaries, material contours, tracked
// points and run parameters, read by `discretize` (docs/formats.md has the grammar).
#include <string>
#include <vector>

#include "sph/geometry/scene.h"

namespace sph::io {

using geometry::MaterialSpec;
using geometry::Scene;
using geometry::TrackSpec;
using geometry::WallSpec;
using geometry::kDefaultSmoothingRatio;

Scene read_scene(const std::string& path);
Scene parse_scene(const std::string& name, const std::string& text);

}  // namespace sph::io
