#pragma once
// The terms of the projection scheme (book 2.3.4; Cummins and Rudman 1999). Its integrator
// (schemes/projection_isph) takes one step in stages, each on the configuration it names, and
// runs every term of the list at each stage in the list's order; a term acts in the stages its
// equation belongs to and passes the others. A new term is one file here plus one registration
// line in projection_terms.cpp plus its parameter rows.
#include <memory>
#include <string>
#include <vector>

#include "sph/core/vec.h"
#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"
#include "sph/terms/term.h"

namespace sph::terms {

enum class ProjectionStage {
  Predictor,    // the intermediate velocity u* from v^n at x^n (body force, viscosity)
  FreeSurface,  // the Dirichlet particles of the pressure equation, at the solve's configuration
  Pressure,     // the pressure (the Poisson solve) and the corrected velocity v^{n+1}
  Correction,   // what acts on v^{n+1} after the pressure (the implicit viscous step)
  Motion,       // the velocity that moves the particles (v^{n+1} unless a term filters it)
  Placement     // corrections of the new positions (shifting, the wall guard)
};

// What the stages read and write. pairs and rho are those of the stage's configuration (x^n
// in the predictor, the solve's from the free surface on); rho is the density the pair sums
// see (walls at rho0).
template <int D>
struct ProjectionStepOf {
  ParticleSetOf<D>& s;
  const neighbors::PairListOf<Vec<D>>& pairs;
  const std::vector<double>& rho;
  std::vector<Vec<D>>& ustar;          // the intermediate velocity
  std::vector<Vec<D>>& vnew;           // the velocity at the end of the step
  const std::vector<Vec<D>>* vmove;    // the velocity that moves the particles (Motion)
  std::vector<Vec<D>>* gauges;         // force on each gauge, or null
  Vec<D> g;                            // the body force of the step
  double dt = 0.0;
  long step = 0;
  double time = 0.0;
  StepReport& report;
};

template <int D>
class ProjectionTermOf {
 public:
  virtual ~ProjectionTermOf() = default;
  // The line `dlsph` prints for the term: the equation and its source.
  virtual std::string describe() const = 0;
  // The fields it reads and writes, by the names of particles/fields.h (u* and v^{n+1} are
  // the integrator's velocities).
  virtual std::string reads() const = 0;
  virtual std::string writes() const = 0;
  virtual void apply(ProjectionStage stage, ProjectionStepOf<D>& st) = 0;
};

// term_line: term.h.

template <int D>
using ProjectionTermListOf = std::vector<std::unique_ptr<ProjectionTermOf<D>>>;

// Runs one stage of every term, in the list's order.
template <int D>
void apply_stage(const ProjectionTermListOf<D>& terms, ProjectionStage stage,
                 ProjectionStepOf<D>& st) {
  for (const auto& t : terms) t->apply(stage, st);
}

}  // namespace sph::terms
