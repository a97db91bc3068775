#pragma once
// The pressure Poisson equation of the projection scheme, book eqs. 2.45-2.50, with the
// Laplacian of Cleary and Monaghan (1999), eq. 2.47:
//   L(p)_i = sum_j V_j 4 / (rho_i + rho_j) (p_i - p_j) r_ij.grad_i W_ij / (r_ij^2 + 0.01 h^2),
// V_j = m_j / rho_j. Multiplying row i by V_i makes the matrix symmetric (entries
// V_i V_j 4/(rho_i + rho_j) F_ij), and the Dirichlet condition p = 0 on free-surface particles
// (eq. 2.115; or p = surface_pressure, below) makes it positive definite, so the book's
// incomplete-Cholesky conjugate gradient (ICCG) applies as it is: IC(0)
// (physics/conjugate_gradient_ic0.h), in the particle order (the lattice order of discretize
// keeps neighbours close).
//
// Unknowns:
//  - material particles not on the free surface, with the source
//      L(p)_i = div u*_i / dt + alpha (rho0 - rho*_i) / (rho0 dt^2);
//    no divergence term and alpha = 1 is the book's density-invariant source (eq. 2.45);
//  - wet wall particles (coupled to the material by at least 10 % of their Laplacian row),
//    whose rows impose the wall condition dp/dn = rho0 g.n in the discrete form
//      sum_j A_ij (p_i - p_j - rho0 g.(x_i - x_j)) = 0,
//    i.e. the pressure minus its hydrostatic part is the harmonic extension of the material's
//    into the wall. Only the right-hand side differs from a fluid row, so the matrix stays
//    symmetric. Dry walls hold p = 0.
#include <string>
#include <vector>

#include "sph/neighbors/pair_list.h"
#include "sph/particles/particle_set.h"
#include "sph/physics/conjugate_gradient_ic0.h"
#include "sph/physics/pressure_solver_amg.h"

namespace sph::physics {

struct PoissonStats {
  int unknowns = 0;
  int iterations = 0;
  double residual = 0.0;   // relative residual |b - K p| / |b|
  bool converged = true;
};

template <int D>
struct PoissonInputOf {
  const ParticleSetOf<D>& particles;
  const neighbors::PairListOf<Vec<D>>& pairs;
  const std::vector<double>& rho;          // rho* of material particles, rho0 for walls
  const std::vector<char>& free_surface;   // material particles with p = 0
  const std::vector<double>& divergence;   // div u* per particle, or empty
  double alpha;                            // weight of the density-invariant source
  double rho0;
  Vec<D> g;
  double dt;
  double h;
  // The pressure of the free-surface particles (their Dirichlet value) [Pa]: 0 (the book), or
  // rho0 |g| times their depth below the free surface (terms/pressure_projection.h).
  double surface_pressure = 0.0;
};
using PoissonInput = PoissonInputOf<2>;

class PressurePoisson {
 public:
  // "iccg" (the book's, default) or "amg" (physics/pressure_solver_amg.h).
  // With amg, a hierarchy serves up to `reuse` steps (physics/pressure_solver_amg.h).
  void set_solver(const std::string& name, int reuse = 1) {
    amg_ = name == "amg";
    amg_solver_.set_reuse(reuse);
  }
  // BoomerAMG hierarchies built so far (0 with ICCG).
  long amg_setups() const { return amg_solver_.setups(); }
  // Solves for p (warm-started from its current values).
  template <int D>
  PoissonStats solve(const PoissonInputOf<D>& in, double tolerance, int max_iterations,
                     std::vector<double>& p);
  // Wall particles that took part in the last solve.
  const std::vector<char>& wet() const { return wet_; }

 private:
  // Pressure of the dry wall particles next to the material, after the solve.
  template <int D>
  void extend_to_dry_walls(const PoissonInputOf<D>& in, std::vector<double>& p) const;

  // The ICCG solver of the book, kept with the matrix and vectors between solves so that
  // their storage is reused.
  std::vector<int> row_;
  std::vector<int> slot_;            // the particle of each unknown (the AMG's fixed slots)
  std::vector<char> wet_;
  std::vector<int> outer_, inner_;   // the matrix (physics/symmetric_rows.h)
  std::vector<double> value_, b_, x_;
  ConjugateGradientIC0 solver_;
  bool amg_ = false;
  AmgSolver amg_solver_;
};

}  // namespace sph::physics
