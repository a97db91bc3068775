#pragma once
// The time loop (book 3.1, dlsph.exe): asks the scheme for its stable step, sub-steps
// when the 2.dat step is too large (or stops with the reason when SUBSTEP = 0), checks every
// step for non-finite values and particles leaving the domain, writes MOVE.MGF, STEP.DAT and
// FORCE.DAT (only when the scene has gauges) every NOUT steps (STEP.DAT also every NHIST steps
// when that is set), a progress line every NSCREEN
// steps on the log stream, checkpoints (CKPTMIN / CKPTSTEPS) with the tables so far put in
// place, the STATUS file, and the restart state at the end.
#include <iosfwd>
#include <string>

#include "sph/io/state_file.h"
#include "sph/config/parameters.h"
#include "sph/particles/particle_set.h"

namespace sph::run {

struct RunOptions {
  std::string caller = "dlsph";   // the tool that runs the loop, for its messages
  std::string dir = ".";          // where outputs go
  std::string provenance;
  std::ostream* log = nullptr;    // progress and summary (stderr); null = silent
  std::ostream* warn = nullptr;   // health warnings (stderr, also when quiet); null = none
  bool write_restart = true;
  // A restart that continues the earlier run's MOVE.MGF, STEP.DAT and FORCE.DAT (their frames
  // and rows before the restart step are kept) instead of starting new ones.
  bool append = false;
  bool checkpoints = true;        // CHECKPOINT.DAT by CKPTMIN / CKPTSTEPS
  bool write_status = true;       // the STATUS file (sph/run/status.h)
};

struct RunSummary {
  long steps = 0;               // steps taken in this run
  long substeps = 0;            // scheme advances (>= steps)
  double simulated = 0.0;       // [s]
  double wall = 0.0;            // [s]
  double particle_steps_per_second = 0.0;
  double max_velocity = 0.0;    // over the run, material particles [m/s]
  double energy_speed = 0.0;    // the speed the scene's energy allows (run/energy_speed.h) [m/s]
  double front = 0.0;           // largest x of a material particle at the end [m]
  double mean_solver_iterations = 0.0;
  double mean_solver_seconds = 0.0;  // wall time of a pressure solve, mean over the steps
  long implicit_steps = 0;
  double mean_viscous_iterations = 0.0;  // the implicit viscous solve's, over the steps that took it
  long amg_setups = 0;          // BoomerAMG hierarchies built (pressure and viscous solves)
  // Largest (sub-)step over the stable bound (eq. 2.108) at its start: at most 1, since a
  // step is sub-stepped, and its rest split again, whenever the bound falls below it.
  double worst_step_ratio = 0.0;
  int interrupted_by = 0;       // SIGINT / SIGTERM that ended the run early, 0 if none
  int warnings = 0;             // health warnings issued
  int checkpoints = 0;          // CHECKPOINT.DAT written
  long wall_corrections = 0;
  int particles = 0;
  std::size_t particle_bytes = 0;
  int frames = 0;
  long outflow_particles = 0;   // removed by the outflow (OUTFLOW = 1)
  double outflow_mass = 0.0;    // their mass [kg/m]
};

// The same loop for a 2D and a 3D particle set.
RunSummary run_simulation(const Parameters& p, ParticleSet& s, const io::StateHeader& start,
                          const RunOptions& options);
RunSummary run_simulation(const Parameters& p, ParticleSet3& s, const io::StateHeader& start,
                          const RunOptions& options);

}  // namespace sph::run
