// fc: 1.dat + 2.dat -> FC.DAT, the initial state (book 3.1, fc.exe): masses, densities by
// summation, free-surface flags, hydrostatic pressure or geostatic stress. The dimension
// (NDIM of 2.dat) is dispatched once, here.
#include <boost/filesystem.hpp>
#include <iostream>

#include "sph/core/cli.h"
#include "sph/core/error.h"
#include "sph/io/book_files.h"
#include "sph/io/file_digest.h"
#include "sph/io/parameters_file.h"
#include "sph/io/particles_file.h"
#include "sph/io/provenance.h"
#include "sph/io/state_file.h"
#include "sph/model/initial_state.h"
#include "sph/model/particle_checks.h"
#include "sph/geometry/wall_normals.h"

namespace {

// The book's own 1.dat (x y ax ay pmat pnbf) and 2.dat (ten bare values) leave out the
// spacing, the wall normals and the layers: they are derived from the particles and said.
template <int D>
sph::ParticleSetOf<D> read_particles_of_either_layout(const sph::Parameters& p) {
  sph::ParticleSetOf<D> s;
  bool book_particles = false;
  if constexpr (D == 2) {
    if (sph::io::is_book_particles("1.dat")) {
      int accelerations = 0;
      s = sph::io::read_book_particles("1.dat", accelerations);
      book_particles = true;
      std::cerr << "fc: 1.dat in the book's layout (x y ax ay pmat pnbf)";
      if (accelerations)
        std::cerr << "; the accelerations of " << accelerations
                  << " lines are not used (the first step computes them)";
      std::cerr << "\n";
    }
  }
  if (!book_particles) s = sph::io::read_particles<D>("1.dat");
  if (s.size() != p.particle_count)
    throw sph::InputError({"2.dat", 1, "N"}, "particle count " + std::to_string(p.particle_count) +
                                                 " but 1.dat holds " + std::to_string(s.size()));
  if constexpr (D == 2) {
    if (book_particles) {
      const sph::geometry::WallNormalsReport w = sph::geometry::derive_wall_normals(s, p.spacing);
      std::cerr << "fc: wall normals and layers derived for " << w.walls
                << " boundary particles (" << w.layers << " layers)\n";
      if (w.unresolved)
        throw sph::InputError({"1.dat", 0, "pmat"},
                              std::to_string(w.unresolved) +
                                  " boundary particles have no open space on the flow's side "
                                  "within 10 spacings: their wall normal cannot be derived");
    }
  }
  return s;
}

template <int D>
int initialise(const sph::Parameters& p, int argc, char** argv) {
  sph::ParticleSetOf<D> s = read_particles_of_either_layout<D>(p);
  // 1.dat and 2.dat of one discretize run record the same scene; a pair from two runs (one
  // file copied or regenerated alone) is refused.
  const auto from1 = sph::io::recorded_sources("1.dat"), from2 = sph::io::recorded_sources("2.dat");
  if (!from1.empty() && !from2.empty() &&
      sph::io::digest_text(from1) != sph::io::digest_text(from2))
    throw sph::InputError({"1.dat", 0, "from"},
                          "1.dat and 2.dat come from two different discretize runs (1.dat from " +
                              sph::io::digest_text(from1) + ", 2.dat from " +
                              sph::io::digest_text(from2) + "); run discretize again");
  sph::model::check_particles(s, p, "1.dat");
  const sph::model::InitialReport r = sph::model::initial_state(s, p);
  sph::io::StateHeader header;
  header.sources = {sph::io::digest_of("1.dat", "1.dat"), sph::io::digest_of("2.dat", "2.dat")};
  sph::io::write_state<D>("FC.DAT", s, p.mode, header, sph::io::provenance("fc", argc, argv));
  std::cerr << "fc: " << (D == 3 ? "3D, " : "") << s.size() << " particles ("
            << s.material_count() << " material), mass " << r.mass << (D == 2 ? " kg/m" : " kg")
            << ", summation density " << r.density_min << " .. " << r.density_max << " kg/m3";
  if (sph::mode_has_pressure(p.mode))
    std::cerr << ", " << r.free_surface << " on the free surface, largest hydrostatic pressure "
              << r.max_pressure << " Pa\n";
  else
    std::cerr << ", largest initial vertical stress " << r.max_pressure << " Pa\n";
  return 0;
}

int body(int argc, char** argv) {
  sph::cli::Parser cli("fc", "[-C DIR]",
                       "Reads 1.dat and 2.dat, checks them, and writes the initial state FC.DAT.",
                       {{"-C", "", "DIR", "work in DIR (default: the current directory)"}}, 0);
  if (!cli.parse(argc, argv)) return 0;
  cli.finish();
  const std::string work = cli.get("-C", ".");
  if (work != ".") boost::filesystem::current_path(work);
  const bool book = sph::io::is_book_parameters("2.dat");
  double off = 0.0;
  const sph::Parameters p =
      book ? sph::io::read_book_parameters("2.dat", &off) : sph::io::read_parameters("2.dat");
  if (book) {
    std::cerr << "fc: 2.dat in the book's layout; derived from 1.dat: spacing DX " << p.spacing
              << " m (median nearest-neighbour distance), h " << p.smoothing_length
              << " m (1.2 DX), STEP.DAT tracks";
    for (const sph::Track& t : p.tracks) std::cerr << " " << t.label << " (particle " << t.id << ")";
    std::cerr << "\n";
    if (off > 0.1)
      std::cerr << "fc: warning: " << 100.0 * off
                << " % of the particles have their nearest neighbour more than 10 % off DX: "
                   "1.dat is not on one lattice, and the derived spacing may not be the one meant\n";
  }
  return p.dimension == 3 ? initialise<3>(p, argc, argv) : initialise<2>(p, argc, argv);
}

}  // namespace

int main(int argc, char** argv) { return sph::cli::guarded_main("fc", body, argc, argv); }
