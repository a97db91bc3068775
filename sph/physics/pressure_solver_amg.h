#pragma once
// Algebraic multigrid for the pressure Poisson equation: conjugate gradients preconditioned by
// one V-cycle of hypre's BoomerAMG (Henson and Yang 2002; Debian libhypre-dev), chosen with
// `ppe_solver amg` (2.dat PPESOLVER). The book's incomplete-Cholesky CG needs more iterations
// the finer the spacing (7.8, 14, 25 per step on the dam break at 1 cm, 5 mm, 2.5 mm; 298 at
// 10^6 particles); multigrid needs about as many at any size, but its setup (coarsening,
// interpolation, the Galerkin products) costs several solves.
//
// The setup is therefore kept for several steps (`amg_reuse`, 2.dat AMGREUSE). The particles
// move little in a step, so the hierarchy built for an earlier matrix stays a good
// preconditioner of the current one: each V-cycle smooths with the current matrix on the
// finest level (hypre takes the matrix of the solve there) and corrects with the earlier
// coarse levels. That preconditioner is still symmetric positive definite, so CG converges to
// the same tolerance on the current matrix; only the iteration count can grow. A hierarchy is
// built again when it has served its steps, when its iterations have grown by half over those
// of its first solve (plus two), when the system's size changed, or at once when a reused
// solve does not converge. The rule counts iterations, not seconds, so a run is reproducible.
//
// A system whose unknowns change from step to step (the pressure's free surface, its dry
// walls) is solved embedded in a fixed set of slots: row r of K at slot[r], the other slots
// identity rows with zero right-hand side, which decouple and leave the solution unchanged.
//
// hypre is built on MPI: the first solve initialises it for this one process (no mpirun
// needed) and it is finalised at exit.
#include "sph/physics/symmetric_rows.h"

#include <memory>

namespace sph::physics {

struct AmgStats {
  int iterations = 0;
  double residual = 0.0;  // relative residual |b - K x| / |b|
  bool converged = false;
  bool setup = false;     // a hierarchy was built for this solve
};

class AmgSolver {
 public:
  AmgSolver(const AmgSolver&) = delete;
  AmgSolver& operator=(const AmgSolver&) = delete;
  AmgSolver();
  ~AmgSolver();
  // The number of solves a hierarchy serves (1, the default: a setup for every solve).
  void set_reuse(int solves) { reuse_ = solves < 1 ? 1 : solves; }
  // Solves K x = b for a symmetric positive definite K (n values each), x holding the warm
  // start on entry.
  AmgStats solve(const SymmetricRows& K, const double* b, double* x, double tolerance,
                 int max_iterations);
  // The same for `count` right-hand sides b[0..count) with one setup (the components of the
  // implicit viscous step); the statistics are the worst over them.
  AmgStats solve(const SymmetricRows& K, const double* const* b, double* const* x, int count,
                 double tolerance, int max_iterations);
  // K embedded in a system of `slots` rows: row r of K is slot[r] (increasing), the other
  // slots identity rows. A hierarchy is reused across solves with the same number of slots.
  AmgStats solve_embedded(const SymmetricRows& K, const int* slot, int slots, const double* b,
                          double* x, double tolerance, int max_iterations);
  // Hierarchies built so far.
  long setups() const { return setups_; }

 private:
  AmgStats run(const SymmetricRows& K, const int* slot, int slots, const double* const* b,
               double* const* x, int count, double tolerance, int max_iterations);
  void assemble(const SymmetricRows& K, const int* slot, int slots);
  void build_hierarchy(double tolerance, int max_iterations);
  void release();
  void* matrix_ = nullptr;  // HYPRE_IJMatrix
  void* rhs_ = nullptr;     // HYPRE_IJVector
  void* sol_ = nullptr;     // HYPRE_IJVector
  void* pcg_ = nullptr;     // HYPRE_Solver
  void* amg_ = nullptr;     // HYPRE_Solver
  int slots_ = -1;          // size of the system the hierarchy was built for
  int reuse_ = 1;
  int age_ = 0;             // solves served by the hierarchy
  int first_iterations_ = 0;
  bool stale_ = true;
  long setups_ = 0;
  struct Work;                  // index arrays in hypre's integer types, kept between solves
  std::unique_ptr<Work> work_;
};

}  // namespace sph::physics
