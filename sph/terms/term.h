#pragma once
// A term is one equation of the book evaluated over the particles: it owns its parameters,
// says what it reads and writes, and adds its part to the rates of the step. A scheme is an
// integrator (how the rates advance the state, and in what order the stages are taken) plus
// an ordered list of terms; `dlsph` prints that list at start (run/run). A new term is one
// file here plus one registration line in the scheme's term list (e.g.
// weakly_compressible_terms.cpp) plus its parameter rows (config/parameters.cpp).
//
// The physics of each term is a plain function over arrays in physics/ (the unit tests call
// those directly); the term is the unit a scheme composes.
#include <memory>
#include <string>
#include <vector>

#include "sph/core/vec.h"
#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"
#include "sph/physics/equation_of_state_tait.h"

namespace sph::terms {

// A number as the term lists print it (shortest form of operator<<: 0.1, 5.84e+06).
std::string term_number(double v);

// The fluid every term of a fluid scheme reads: its equation of state (rho0; c0 once the
// scheme has resolved it from the column; gamma), viscosity and resolution, and the body
// force of the present evaluation. Owned by the scheme; terms hold a reference.
template <int D>
struct FluidOf {
  physics::TaitEOS eos;
  double viscosity = 0.0;   // dynamic [Pa s]
  double h = 0.0;           // smoothing length [m]
  double dx = 0.0;          // initial spacing [m]
  Vec<D> g{};               // body force [m/s2]
};

// What one (sub-)step did, for the progress line and the run summary.
struct StepReport {
  int solver_iterations = 0;     // pressure Poisson (water) or implicit viscosity iterations
  double solver_residual = 0.0;  // relative residual of the last solve
  double solver_seconds = 0.0;   // wall time of the pressure solve (assembly, setup, iterations)
  int implicit_iterations = 0;   // implicit viscous solve, when used
  int amg_setups = 0;            // BoomerAMG hierarchies built (physics/pressure_solver_amg.h)
  int free_surface = 0;          // particles with the Dirichlet condition
  int wall_corrections = 0;      // particles put back by the wall guard
  int plastic = 0;               // particles on the yield surface (EP modes)
};

// When in an evaluation of the rates a term runs: the density rate of the present
// configuration, then the state that follows from the density (pressures, the walls' state),
// then the forces.
enum class Stage { DensityRate, State, Force };

// What one evaluation reads and writes. The views rho, v and c are what the pair terms see:
// the fluid schemes pass the particles' own density and velocity; the solid scheme the density
// with the walls at rho0 and the walls' presented velocity (physics/solid_boundary.h). c is
// the signal speed of each particle (the artificial viscosity's).
template <int D>
struct RatesOf {
  ParticleSetOf<D>& s;
  const neighbors::PairListOf<Vec<D>>& pairs;
  const std::vector<char>& active;   // the particles the rates move (the material)
  const std::vector<double>& rho;    // densities the pair terms see [kg/m3]
  const std::vector<Vec<D>>& v;      // velocities the pair terms see [m/s]
  const std::vector<double>& c;      // signal speed per particle [m/s]
  std::vector<double>& drho;         // density rate [kg/m3/s]
  std::vector<Vec<D>>& acc;          // acceleration [m/s2], without the body force
  std::vector<Vec<D>>* gauges;       // force on each gauge [N/m in 2D, N in 3D], or null
};

template <int D>
class TermOf {
 public:
  virtual ~TermOf() = default;
  virtual Stage stage() const = 0;
  // The line `dlsph` prints for the term: the equation and its source.
  virtual std::string describe() const = 0;
  // The fields it reads and writes, by the names of particles/fields.h (drho and acc are the
  // scheme's rates).
  virtual std::string reads() const = 0;
  virtual std::string writes() const = 0;
  virtual void apply(RatesOf<D>& r) = 0;
};

template <int D>
using TermListOf = std::vector<std::unique_ptr<TermOf<D>>>;

// "describe  [reads -> writes]", the line of the term list: of any scheme's terms (TermOf,
// MixtureTermOf, ProjectionTermOf), which all say these three things.
template <class Term>
std::string term_line(const Term& t) {
  return t.describe() + "  [" + t.reads() + " -> " + t.writes() + "]";
}

// Runs the terms of one stage, in their order: a list of terms that each name their Stage and
// apply to the scheme's context (RatesOf for TermOf, MixtureOf for MixtureTermOf).
template <class TermList, class Context>
void apply_stage(const TermList& terms, Stage stage, Context& context) {
  for (const auto& t : terms)
    if (t->stage() == stage) t->apply(context);
}

}  // namespace sph::terms
