#pragma once
// Backward-Euler viscous step for the stiff viscosities of Bingham soil (eta_max up to 1e10
// Pa s at the book's dt = 0.005 s, far past the explicit limit 0.125 h^2/nu of eq. 2.108):
//   m_i u*_i - dt m_i sum_j K_ij (u*_i - u*_j) = m_i (u^n_i + dt g)
// with K_ij the Morris et al. (1997) coefficients of viscosity_morris. Multiplied by m_i the
// material-material part is symmetric (m_i m_j (mu_i + mu_j) / (rho_i rho_j) F_ij), and a wall
// neighbour with its no-slip factor beta (eq. 2.120) adds to the diagonal and to the right-hand
// side only, so the matrix is symmetric positive definite and conjugate gradients apply; one
// factorisation serves both velocity components.
//
// The solver, in 2D: conjugate gradients preconditioned by IC(0) (conjugate_gradient_ic0.h)
// from the current velocities, on a budget of iterations, and past it a sparse Cholesky
// factorisation (Eigen SimplicialLDLT, AMD ordering) up to 2e5 unknowns; in 3D (where the
// factor fills too much) IC(0) CG to convergence and, should it fail, Eigen's
// incomplete-Cholesky CG on the scaled matrix. Why both: the
// Bingham cap eta_max makes the system's condition number about 1 + dt eta_max / (rho h^2)
// times the graph-Laplacian spread, 1e6..1e12 for the book's cases, and the equivalent viscosity
// jumps by up to ten decades between neighbours at a yield surface. CG then needs hundreds to
// thousands of iterations per step, and the iteration count (hence the step's cost) follows
// the yield state. A factorisation costs the same at any conditioning and returns the solution
// to rounding (measured on a 1600-particle yield slump at eta_max = 1e8, 600 steps: 10 s
// direct, 8 s with a scaled ICCG, the same deposit; on a 1800-particle block with
// mu jumping between 1 and 1e10 Pa s, the CG solution at tolerance 1e-8 and the direct one
// agree to 1e-9 m/s), so the step's cost no longer depends on eta_max. A moderate contrast
// (a constant viscosity, as Hamada's 2100 Pa s in book 6.3) converges in about ten
// iterations, several times cheaper than the factorisation. The budget is about the cost of
// one factorisation; a system that exhausts it goes to the factorisation, and so do the next
// kDirectStreak solves of the same solver, before the iterative path is tried again.
#include <vector>

#include "sph/physics/conjugate_gradient_ic0.h"
#include "sph/physics/pressure_solver_amg.h"
#include "sph/physics/viscosity_morris.h"

namespace sph::physics {

struct ImplicitViscosityStats {
  int iterations = 0;       // the larger of the two components
  double residual = 0.0;
  bool converged = true;
  bool direct = false;      // solved by the sparse Cholesky factorisation
  bool amg_setup = false;   // viscous_solver amg built a hierarchy for this step
};

// Keeps the matrix, the factor and the vectors between steps (no allocation once the sizes
// settle) and which path the last solves took.
template <int D>
class ImplicitViscousSolver {
 public:
  // On entry u holds u^n + dt * (explicit accelerations) for material particles; on return u*.
  ImplicitViscosityStats step(const ViscosityInputOf<D>& in, double dt, double tolerance,
                              int max_iterations, std::vector<Vec<D>>& u);

 private:
  // The Morris form: one matrix over the unknown particles, a right-hand side per component.
  void assemble_components(const ViscosityInputOf<D>& in, double dt, const std::vector<Vec<D>>& u,
                           int nu);
  // The central form (viscosity_morris.h): one matrix over the D components of every unknown.
  void assemble_coupled(const ViscosityInputOf<D>& in, double dt, const std::vector<Vec<D>>& u,
                        int nu);

  std::vector<int> row_, starts_, outer_, inner_;   // the matrix (physics/symmetric_rows.h)
  std::vector<double> value_, b_[D], sol_[D];
  ConjugateGradientIC0 cg_;
  AmgSolver amg_;         // viscous_solver amg: its hierarchy kept for in.amg_reuse steps
  int direct_left_ = 0;   // solves still to take the factorisation directly
};

// One step with a fresh solver (tests, single calls).
template <int D>
ImplicitViscosityStats implicit_viscous_step(const ViscosityInputOf<D>& in, double dt,
                                             double tolerance, int max_iterations,
                                             std::vector<Vec<D>>& u);

}  // namespace sph::physics
