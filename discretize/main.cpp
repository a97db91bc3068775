// discretize: scene file -> 1.dat (particles) and 2.dat (parameters), book 3.2.2 "Discretize".
#include <algorithm>
#include <boost/filesystem.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "sph/core/cli.h"
#include "sph/core/error.h"
#include "sph/core/memory.h"
#include "sph/geometry/particle_estimate.h"
#include "sph/geometry/discretize.h"
#include "sph/geometry/extrude.h"
#include "sph/io/file_digest.h"
#include "sph/io/parameters_file.h"
#include "sph/io/particles_file.h"
#include "sph/io/provenance.h"
#include "sph/io/scene_file.h"
#include "sph/io/raster_file.h"
#include "sph/io/terrain_file.h"
#include "sph/geometry/terrain3.h"

namespace {

template <int D>
void report(const sph::io::Scene& scene, const sph::geometry::DiscretizationOf<D>& d,
            const std::string& out, const std::string& prov, const std::string& from) {
  sph::io::write_particles(out + "/1.dat", d.particles, prov, from);
  sph::io::write_parameters(out + "/2.dat", d.params, prov, from);
  std::cerr << "discretize: " << (scene.title.empty() ? scene.path : scene.title) << ": "
            << (D == 3 ? "3D, " : "") << d.particles.size() << " particles, spacing "
            << d.params.spacing << " m, h " << d.params.smoothing_length << " m\n";

  for (const auto& mc : d.material_counts) {
    std::cerr << "  material " << mc.first << ": " << mc.second << " particles\n";
    // A release zone: the area it was given against the area its particles stand for.
    double area = 0.0;
    bool release = false;
    for (const sph::geometry::MaterialSpec& m : scene.materials)
      if (m.id == mc.first && m.release) {
        area += std::abs(sph::geometry::signed_area(m.contour));
        release = true;
      }
    if (!release) continue;
    const double dx = d.params.spacing, got = mc.second * dx * dx;
    const double diff = 100.0 * (got - area) / area;
    char line[200];
    std::snprintf(line, sizeof line,
                  "  release %d: %.6g m3 per metre width in the scene, %.6g m3 discretised "
                  "(N dx^2), %+.2f %%\n", mc.first, area, got, diff);
    std::cerr << line;
    if (std::abs(diff) > 2.0)
      std::cerr << "discretize: warning: release " << mc.first << " is discretised " << diff
                << " % off its volume; a finer spacing follows it closer\n";
  }
  if (scene.has_terrain && !scene.has_terrain3) {
    sph::io::write_terrain_profile(out + "/TERRAIN.DAT", scene, prov);
    std::cerr << "  terrain " << scene.terrain.name << ": " << scene.terrain.profile.size()
              << " profile points from " << scene.terrain.source << "; TERRAIN.DAT\n";
  }
  std::cerr << "  boundary: " << d.boundary_count << " particles\n";
  for (const sph::Track& t : d.params.tracks)
    std::cerr << "  track " << t.label << ": particle " << t.id << "\n";
}

// A spacing far too fine for the machine is refused before anything is allocated, with the
// estimate and the limit.
void check_size(const sph::io::Scene& scene, double max_gb) {
  const double n = sph::geometry::estimate_particles(scene);
  const double per = scene.params.dimension == 3 ? sph::geometry::kRunBytesPerParticle3
                                                 : sph::geometry::kRunBytesPerParticle2;
  const double limit = max_gb > 0 ? max_gb * 1e9 : static_cast<double>(sph::available_memory_bytes());
  if (!(limit > 0) || n * per <= limit) return;
  char msg[400];
  std::snprintf(msg, sizeof msg,
                "spacing %g m gives about %.3g particles; a run of them needs about %.3g GB "
                "(%.0f bytes per particle), more than the %.3g GB %s; choose a larger spacing%s",
                scene.params.spacing, n, n * per / 1e9, per, limit / 1e9,
                max_gb > 0 ? "given by --max-memory" : "this machine has available",
                max_gb > 0 ? "" : " or raise the limit with --max-memory GB");
  throw sph::InputError({scene.path, scene.spacing_line, "spacing"}, msg);
}

int body(int argc, char** argv) {
  sph::cli::Parser cli(
      "discretize", "SCENE [-o DIR] [-C DIR]",
      "Fills the material contours of a scene file on the particle lattice, lays the\n"
      "pseudo-boundary layers along its wall polylines and writes 1.dat and 2.dat\n"
      "(docs/formats.md). Particle counts go to stderr.",
      {{"-C", "", "DIR", "work in DIR (default: the current directory)"},
       {"-o", "", "DIR", "write 1.dat and 2.dat to DIR (default: the work directory)"},
       {"--max-memory", "", "GB", "largest memory a run of the scene may need (default: what the machine has available)"}},
      1);
  if (!cli.parse(argc, argv)) return 0;
  if (cli.positional().empty()) cli.problem("missing the scene file");
  const double max_gb = cli.get_double("--max-memory", 0.0);
  if (cli.has("--max-memory") && !(max_gb > 0)) cli.problem("--max-memory: must be positive [GB]");
  cli.finish();
  const std::string work = cli.get("-C", ".");
  if (work != ".") boost::filesystem::current_path(work);
  const std::string out = cli.get("-o", ".");
  if (out != ".") boost::filesystem::create_directories(out);

  const sph::io::Scene scene = sph::io::read_scene(cli.positional()[0]);
  check_size(scene, max_gb);
  const std::string prov = sph::io::provenance("discretize", argc, argv);
  // 1.dat and 2.dat both record the scene they were made from: fc refuses a pair from two
  // different runs.
  const std::string from = sph::io::digest_text({sph::io::digest_of(
      scene.path, boost::filesystem::path(scene.path).filename().string())});
  if (scene.has_terrain3) {
    sph::geometry::Terrain3Grid grid;
    const auto d = sph::geometry::discretize_terrain3(scene.terrain3, scene.params, scene.tracks,
                                                      scene.path, grid);
    report(scene, d, out, prov, from);
    const double dx = d.params.spacing;
    // Each release: the volume of its input against N dx^3 (releases sharing an id are
    // reported together).
    std::vector<int> done;
    for (std::size_t q = 0; q < scene.terrain3.releases.size(); ++q) {
      const int id = scene.terrain3.releases[q].id;
      if (std::find(done.begin(), done.end(), id) != done.end()) continue;
      done.push_back(id);
      double input = 0.0;
      for (std::size_t r = 0; r < scene.terrain3.releases.size(); ++r)
        if (scene.terrain3.releases[r].id == id) input += grid.release_volumes[r];
      int count = 0;
      for (const auto& mc : d.material_counts)
        if (mc.first == id) count = mc.second;
      const double got = count * dx * dx * dx;
      char line[256];
      std::snprintf(line, sizeof line,
                    "  release %d: %.6g m3 in the input, %.6g m3 discretised (N dx^3), %+.2f %%\n",
                    id, input, got, input > 0 ? 100.0 * (got - input) / input : 0.0);
      std::cerr << line;
      if (input > 0 && std::abs(got - input) > 0.02 * input)
        std::cerr << "discretize: warning: release " << id
                  << " is discretised more than 2 % off its volume; a finer spacing follows it closer\n";
    }
    sph::io::write_raster(out + "/BED.tif", sph::geometry::grid_raster(grid, grid.bed, "BED.tif"));
    sph::io::write_raster(out + "/SURFACE.tif",
                          sph::geometry::grid_raster(grid, grid.surface, "SURFACE.tif"));
    std::cerr << "  terrain " << scene.terrain3.name << ": " << grid.cols << " x " << grid.rows
              << " columns of " << dx << " m from " << scene.terrain3.source << ", local origin at map ("
              << std::to_string(grid.origin_x) << ", " << std::to_string(grid.origin_y)
              << "); BED.tif, SURFACE.tif\n";
  } else if (scene.params.dimension == 3)
    report(scene, sph::geometry::discretize3(scene), out, prov, from);
  else
    report(scene, sph::geometry::discretize(scene), out, prov, from);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sph::cli::guarded_main("discretize", body, argc, argv); }
