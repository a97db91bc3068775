#pragma once
// A saturated block for the soil-water tests: 0.1 x 0.1 m of sand (material 2) with water
// (material 1) in its pores and `water_height` m of it from the floor, in a 0.2 m box, at 1 cm;
// `extra` adds scene lines. Discretised and given fc's initial state.
#include <string>

#include "sph/geometry/discretize.h"
#include "sph/io/scene_file.h"
#include "sph/model/initial_state.h"

namespace sph::testing {

struct SoilWaterBlock {
  Parameters p;
  ParticleSet s;
};

inline SoilWaterBlock saturated_block(const std::string& extra, double water_height = 0.1) {
  const std::string h = std::to_string(water_height);
  const std::string text =
      "mode soil-water\ndensity 1000\nsoil_density 2650\nporosity 0.4\npermeability 1e-4\n"
      "young 1e7\npoisson 0.3\nspacing 0.01\nsteps 1\ndt 1e-5\ngravity 0 -9.8\n" + extra +
      "\nboundary box layers 3\n 0 0.2\n 0 0\n 0.2 0\n 0.2 0.2\nend\n"
      "material 1 water\n 0 0\n 0.1 0\n 0.1 " + h + "\n 0 " + h + "\nend\n"
      "material 2 sand\n 0 0\n 0.1 0\n 0.1 0.1\n 0 0.1\nend\n";
  geometry::Discretization d = geometry::discretize(io::parse_scene("t", text));
  SoilWaterBlock b{d.params, d.particles};
  model::initial_state(b.s, b.p);
  return b;
}

}  // namespace sph::testing
