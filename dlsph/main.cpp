// dlsph: FC.DAT (or a restart state) + 2.dat -> STEP.DAT, MOVE.MGF, FORCE.DAT (book 3.1,
// dlsph.exe). Progress on stderr; nothing on stdout.
#include <algorithm>
#include <boost/filesystem.hpp>
#include <cmath>
#include <iostream>
#include <limits>
#include <type_traits>

#include "sph/core/cli.h"
#include "sph/core/error.h"
#include "sph/io/file_digest.h"
#include "sph/io/parameters_file.h"
#include "sph/io/provenance.h"
#include "sph/io/state_file.h"
#include "sph/model/particle_checks.h"
#include "sph/output/book_layout.h"
#include "sph/run/interrupt.h"
#include "sph/run/run.h"

namespace {

int body(int argc, char** argv) {
  sph::cli::Parser cli(
      "dlsph", "[-C DIR] [--steps N] [--dt DT] [--restart FILE] [--no-substep] [--quiet]",
      "Advances the state of FC.DAT with the parameters of 2.dat and writes MOVE.MGF,\n"
      "STEP.DAT, FORCE.DAT (when the scene has force gauges) and RESTART.DAT.",
      {{"-C", "", "DIR", "work in DIR (default: the current directory)"},
       {"--steps", "", "N", "steps to run (overrides NSTEP of 2.dat; after --restart, the steps beyond the restart state)"},
       {"--dt", "", "DT", "time interval [s] (overrides DT of 2.dat)"},
       {"--output-every", "", "N", "steps between file outputs (overrides NOUT)"},
       {"--restart", "", "FILE", "start from a state written by dlsph (e.g. RESTART.DAT) and append to the outputs"},
       {"--no-substep", "", "", "stop instead of sub-stepping when DT is unstable"},
       {"--vtk", "", "", "also write ParaView frames MOVE.pvd + MOVE_NNNNN.vtu (as VTK 1 in 2.dat)"},
       {"--legacy-output", "", "", "also write book/MOVE.MGF and book/STEP.DAT in the book's layouts (bare numbers)"},
       {"--quiet", "-q", "", "no progress lines"}},
      0);
  if (!cli.parse(argc, argv)) return 0;
  // A value that is not a number is reported by the getter (and left at the fallback, which
  // the range checks below then skip): one message per bad option.
  constexpr long kUnset = std::numeric_limits<long>::min();
  const long steps = cli.get_long("--steps", kUnset);
  const double dt = cli.get_double("--dt", std::numeric_limits<double>::quiet_NaN());
  const long nout = cli.get_long("--output-every", kUnset);
  if (steps != kUnset && steps < 0) cli.problem("--steps: must not be negative");
  if (!std::isnan(dt) && !(dt > 0)) cli.problem("--dt: must be positive");
  if (nout != kUnset && nout < 1) cli.problem("--output-every: must be at least 1");
  cli.finish();
  const std::string work = cli.get("-C", ".");
  if (work != ".") boost::filesystem::current_path(work);

  sph::Parameters p = sph::io::read_parameters("2.dat");
  if (steps >= 0) p.steps = steps;
  if (dt > 0) p.dt = dt;
  if (nout > 0) p.output_every = nout;
  if (cli.has("--no-substep")) p.substep = 0;
  if (cli.has("--vtk")) p.vtk = 1;
  const std::string state = cli.get("--restart", "FC.DAT");
  sph::run::RunOptions opt;
  opt.provenance = sph::io::provenance("dlsph", argc, argv);
  opt.log = cli.has("--quiet") ? nullptr : &std::cerr;
  opt.warn = &std::cerr;
  // A restart continues the earlier tables when they are there (kill + restart ends with the
  // tables of an unbroken run); in a fresh folder it starts new ones.
  opt.append = cli.has("--restart") && boost::filesystem::exists("MOVE.MGF") &&
               boost::filesystem::exists("STEP.DAT");
  sph::run::install_interrupt_handlers();
  sph::io::StateHeader header;
  // The dimension (NDIM of 2.dat) is dispatched once, here.
  auto run = [&](auto dim) {
    constexpr int D = decltype(dim)::value;
    sph::ParticleSetOf<D> s =
        sph::io::read_state<D>(state, p.mode, p.particle_count, header, p.outflow == 1);
    // A state records the 1.dat and 2.dat fc made it from: one left from an earlier fc run
    // (fc failed since, or 2.dat was edited) is refused. A restart may go on with an edited
    // 2.dat (more steps, another output interval), not with another 1.dat.
    std::vector<sph::io::FileDigest> from = header.sources;
    if (cli.has("--restart"))
      from.erase(std::remove_if(from.begin(), from.end(),
                                [](const sph::io::FileDigest& d) { return d.name != "1.dat"; }),
                 from.end());
    sph::io::check_made_from(state, from, ".", "run fc again");
    sph::model::check_speeds(s, state, header.first_row_line - 1);
    return sph::run::run_simulation(p, s, header, opt);
  };
  const sph::run::RunSummary sum = p.dimension == 3 ? run(std::integral_constant<int, 3>{})
                                                    : run(std::integral_constant<int, 2>{});
  if (cli.has("--legacy-output")) {
    const int frames = sph::output::write_book_layouts(".");
    std::cerr << "dlsph: book/MOVE.MGF (" << frames
              << " snapshots) and book/STEP.DAT in the book's layouts\n";
  }
  // Interrupted: outputs closed and RESTART.DAT written; the shell's status of that signal.
  if (sum.interrupted_by) {
    std::cerr << "dlsph: interrupted at step " << sum.steps + header.step
              << "; outputs closed, RESTART.DAT written (resume with --restart RESTART.DAT)\n";
    return 128 + sum.interrupted_by;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sph::cli::guarded_main("dlsph", body, argc, argv); }
