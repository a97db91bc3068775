// fc: 1.dat + 2.dat -> FC.DAT, the initial state (book 3.1, fc.exe): masses, densities by
// summation, free-surface flags, hydrostatic pressure or geostatic stress. The dimension
// (NDIM of 2.dat) is dispatched once, here.
#include <boost/filesystem.hpp>
#include <iostream>

#include "sph/core/cli.h"
#include "sph/core/error.h"
#include "sph/io/parameters_file.h"
#include "sph/io/particles_file.h"
#include "sph/io/provenance.h"
#include "sph/io/state_file.h"
#include "sph/model/initial_state.h"
#include "sph/model/particle_checks.h"

namespace {

template <int D>
int initialise(const sph::Parameters& p, int argc, char** argv) {
  sph::ParticleSetOf<D> s = sph::io::read_particles<D>("1.dat");
  if (s.size() != p.particle_count)
    throw sph::InputError({"2.dat", 1, "N"}, "particle count " + std::to_string(p.particle_count) +
                                                 " but 1.dat holds " + std::to_string(s.size()));
  sph::model::check_particles(s, p, "1.dat");
  const sph::model::InitialReport r = sph::model::initial_state(s, p);
  sph::io::write_state<D>("FC.DAT", s, p.mode, {0, 0.0}, sph::io::provenance("fc", argc, argv));
  std::cerr << "fc: " << (D == 3 ? "3D, " : "") << s.size() << " particles ("
            << s.material_count() << " material), mass " << r.mass << (D == 2 ? " kg/m" : " kg")
            << ", summation density " << r.density_min << " .. " << r.density_max << " kg/m3";
  if (sph::is_hydrodynamic(p.mode))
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
  const sph::Parameters p = sph::io::read_parameters("2.dat");
  return p.dimension == 3 ? initialise<3>(p, argc, argv) : initialise<2>(p, argc, argv);
}

}  // namespace

int main(int argc, char** argv) { return sph::cli::guarded_main("fc", body, argc, argv); }
