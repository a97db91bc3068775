#pragma once
// A time-stepping scheme orders the terms of one mode (book 3.1: the modules of fc/dlsph).
// The run driver (run/run) owns the loop, the output and the sub-stepping; a scheme only
// advances the particle set by one step of a given size and says how large a step it can take.
// Dispatch is once per step; the per-pair loops inside are plain functions over arrays.
#include <string>
#include <vector>

#include "sph/core/vec.h"
#include "sph/particles/particle_set.h"
#include "sph/terms/term.h"

namespace sph::schemes {

// What one (sub-)step did (terms/term.h).
using terms::StepReport;

// The stable step of the current state and which limit sets it (book eq. 2.108).
struct StepBound {
  double dt = 0.0;
  // "CFL", "force", "viscous", "elastic wave", ...: a string literal (the bound is taken at
  // every step, and a literal costs no allocation).
  const char* limit = "none";
};

// A scheme's own measure of its health at an output frame: level 0 is sound, above 1 the run
// warns (run/run: when it first passes 1 and each time it doubles; STOPWARN 1 stops), with
// `what` naming the measure, where and what not to trust.
struct Health {
  double level = 0.0;
  std::string what;
};

// A number as the term lists print it (terms/term.h).
using terms::term_number;

template <int D>
class SchemeOf {
 public:
  using Particles = ParticleSetOf<D>;
  virtual ~SchemeOf() = default;
  virtual std::string name() const = 0;
  // The terms this scheme evaluates, for the log line at start (what a scene leaves out shows).
  virtual std::vector<std::string> terms() const = 0;
  // Called once before the first step (and after a restart or an outflow removal), at the
  // run's time then (the time-dependent body force, physics/body_force.h, is taken there).
  virtual void prepare(Particles& s, double time) = 0;
  virtual StepBound stable_step(const Particles& s) const = 0;
  // Advances s by dt; throws NumericalError when the state cannot be advanced.
  virtual void advance(Particles& s, double dt, long step, double time, StepReport& report) = 0;
  // Called before a frame is written: fields only the output reads (e.g. a free-surface flag
  // that no term uses) are set here rather than every step.
  virtual void prepare_output(Particles&) {}
  // The scheme's health at an output frame (after prepare_output); sound by default.
  virtual Health health(const Particles&) const { return {}; }
  // The force the material exerted on each gauge in the last step [N/m], gauge k at k-1.
  virtual const std::vector<Vec<D>>& gauge_forces() const = 0;
};

using Scheme = SchemeOf<2>;
using Scheme3 = SchemeOf<3>;

}  // namespace sph::schemes
