#pragma once
// Algebraic multigrid for the pressure Poisson equation: conjugate gradients preconditioned by
// one V-cycle of hypre's BoomerAMG (Henson and Yang 2002; Debian libhypre-dev), chosen with
// `ppe_solver amg` (2.dat PPESOLVER). The book's incomplete-Cholesky CG needs more iterations
// the finer the spacing (7.8, 14, 25 per step on the dam break at 1 cm, 5 mm, 2.5 mm; 298 at
// 10^6 particles); multigrid needs about as many at any size, and pays a setup per solve.
// hypre is built on MPI: the first solve initialises it for this one process (no mpirun
// needed) and it is finalised at exit.
#include "sph/physics/symmetric_rows.h"

namespace sph::physics {

struct AmgStats {
  int iterations = 0;
  double residual = 0.0;  // relative residual |b - K x| / |b|
  bool converged = false;
};

class AmgSolver {
 public:
  AmgSolver() = default;
  AmgSolver(const AmgSolver&) = delete;
  AmgSolver& operator=(const AmgSolver&) = delete;
  ~AmgSolver();
  // Solves K x = b for a symmetric positive definite K (n values each), x holding the warm
  // start on entry.
  AmgStats solve(const SymmetricRows& K, const double* b, double* x, double tolerance,
                 int max_iterations);
  // The same for `count` right-hand sides b[0..count) with one setup (the components of the
  // implicit viscous step); the statistics are the worst over them.
  AmgStats solve(const SymmetricRows& K, const double* const* b, double* const* x, int count,
                 double tolerance, int max_iterations);

 private:
  void release();
  void* matrix_ = nullptr;  // HYPRE_IJMatrix
  void* rhs_ = nullptr;     // HYPRE_IJVector
  void* sol_ = nullptr;     // HYPRE_IJVector
};

}  // namespace sph::physics
