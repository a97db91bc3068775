#include "sph/physics/viscosity_implicit.h"

#include "sph/physics/pressure_solver_amg.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>

#include "sph/physics/wall_geometry.h"

namespace sph::physics {

namespace {
// Unknowns up to which the system is factorised directly (a 2D sparse Cholesky of 2e5 rows
// with ~20 neighbours per row stays within a few hundred MB and well under a second). In 3D
// the rows hold ~100 neighbours and the factor fills far more: on the Tangjiashan landslide
// (2,581 unknowns) the factorisation took half the run's time, and the scaled ICCG below gave
// the same run (runout and rear travel equal to 2e-5 relative) in half the wall time (126 s
// against 250 s), so 3D always takes the iterative path.
constexpr int kDirectLimit = 200000;
}  // namespace

template <int D>
ImplicitViscosityStats implicit_viscous_step(const ViscosityInputOf<D>& in, double dt,
                                             double tolerance, int max_iterations,
                                             std::vector<Vec<D>>& u) {
  using V = Vec<D>;
  const ParticleSetOf<D>& s = in.particles;
  const neighbors::PairListOf<V>& pl = in.pairs;
  const int n = s.size();
  const double eta2 = 0.01 * in.h * in.h;
  std::vector<int> row(n, -1);
  int nu = 0;
  for (int i = 0; i < n; ++i)
    if (!s.is_boundary(i)) row[i] = nu++;
  ImplicitViscosityStats st;
  if (nu == 0) return st;

  std::vector<int> start(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    int c = 0;
    if (row[i] >= 0) {
      c = 1;
      for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) c += row[pl.j[k]] >= 0;
    }
    start[i + 1] = start[i] + c;
  }
  std::vector<Eigen::Triplet<double>> trip(start[n]);
  Eigen::VectorXd b[D], guess[D];
  for (int a = 0; a < D; ++a) {
    b[a].resize(nu);
    guess[a].resize(nu);
  }
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const int ri = row[i];
    if (ri < 0) continue;
    double diag = s.m[i];
    V rhs = u[i] * s.m[i];
    int t = start[i] + 1;
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      const int j = pl.j[k];
      if (!in.viscous_walls && s.is_boundary(j)) continue;
      const double f = dot(pl.rij[k], pl.gradW[k]) / (pl.r[k] * pl.r[k] + eta2);
      // -dt m_i K_ij >= 0: the coefficient of (u_i - u_j) on the left-hand side.
      const double c = -dt * s.m[i] * s.m[j] * (in.mu[i] + in.mu[j]) / (in.rho[i] * in.rho[j]) * f;
      if (s.is_boundary(j)) {
        const double beta = noslip_factor(s, j, s.x[i], in.dx, in.beta_max);
        diag += c * beta;
        rhs += s.v[j] * (c * beta);
      } else {
        diag += c;
        trip[t++] = Eigen::Triplet<double>(ri, row[j], -c);
      }
    }
    if (in.drag && in.drag->k[i] > 0) {
      // Coulomb wall drag (wall_friction_coulomb.h), implicit: m_i du/dt = -k_i (u_i - v_wall).
      const double kd = dt * in.drag->impulse_factor * in.drag->k[i];
      diag += kd;
      rhs += in.drag->v_wall[i] * kd;
    }
    trip[start[i]] = Eigen::Triplet<double>(ri, ri, diag);
    for (int a = 0; a < D; ++a) {
      b[a][ri] = rhs[a];
      guess[a][ri] = u[i][a];
    }
  }
  Eigen::SparseMatrix<double> A(nu, nu);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::VectorXd sol[D];
  bool solved = false;
  if (in.amg) {
    // CG with BoomerAMG on the Jacobi-scaled system (unit diagonal: the cap's ten decades of
    // viscosity become the off-diagonal spread, which the algebraic coarsening follows); one
    // setup serves the components. Not converged: the solvers below take over.
    Eigen::VectorXd d = A.diagonal().cwiseSqrt().cwiseInverse();
    Eigen::SparseMatrix<double> As = d.asDiagonal() * A * d.asDiagonal();
    Eigen::VectorXd bs[D], ys[D];
    for (int a = 0; a < D; ++a) {
      bs[a] = d.cwiseProduct(b[a]);
      ys[a] = guess[a].cwiseQuotient(d);
    }
    AmgSolver amg;
    const AmgStats a = amg.solve(As, bs, ys, D, tolerance, max_iterations);
    if (a.converged) {
      for (int c = 0; c < D; ++c) sol[c] = d.cwiseProduct(ys[c]);
      st.iterations = a.iterations;
      st.residual = a.residual;
      st.converged = true;
      solved = true;
    }
  }
  if (!solved && nu <= kDirectLimit && D == 2) {
    // Sparse Cholesky (LDL^T, AMD ordering): its cost does not depend on the conditioning,
    // which the Bingham cap makes extreme (see the header); one factorisation serves both
    // velocity components.
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
    if (ldlt.info() == Eigen::Success) {
      solved = true;
      for (int a = 0; a < D; ++a) {
        sol[a] = ldlt.solve(b[a]);
        solved = solved && ldlt.info() == Eigen::Success && sol[a].allFinite();
      }
      if (solved) {
        st.iterations = 1;
        st.residual = 0.0;
        for (int a = 0; a < D; ++a)
          st.residual = std::max(st.residual,
                                 (A * sol[a] - b[a]).norm() / std::max(b[a].norm(), 1e-300));
        st.converged = true;
        st.direct = true;
      }
    }
  }
  if (!solved) {
    // Conjugate gradients on the Jacobi-scaled system: the scaling D^-1/2 A D^-1/2 makes
    // the diagonal one, so the incomplete Cholesky of the scaled matrix needs no shift.
    Eigen::VectorXd d = A.diagonal().cwiseSqrt().cwiseInverse();
    Eigen::SparseMatrix<double> As = d.asDiagonal() * A * d.asDiagonal();
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                             Eigen::IncompleteCholesky<double, Eigen::Lower,
                                                       Eigen::AMDOrdering<int>>>
        cg;
    cg.setTolerance(tolerance);
    cg.setMaxIterations(max_iterations);
    cg.compute(As);
    auto solve = [&](const Eigen::VectorXd& b, const Eigen::VectorXd& x0, Eigen::VectorXd& x) {
      Eigen::VectorXd y0 = x0.cwiseQuotient(d);
      Eigen::VectorXd y = cg.solveWithGuess(d.cwiseProduct(b), y0);
      x = d.cwiseProduct(y);
      st.iterations = std::max(st.iterations, static_cast<int>(cg.iterations()));
      st.residual = std::max(st.residual, cg.error());
      st.converged = st.converged && cg.info() == Eigen::Success;
    };
    for (int a = 0; a < D; ++a) solve(b[a], guess[a], sol[a]);
  }
  for (int i = 0; i < n; ++i)
    if (row[i] >= 0)
      for (int a = 0; a < D; ++a) u[i][a] = sol[a][row[i]];
  return st;
}

template ImplicitViscosityStats implicit_viscous_step<2>(const ViscosityInputOf<2>&, double,
                                                         double, int, std::vector<Vec2>&);
template ImplicitViscosityStats implicit_viscous_step<3>(const ViscosityInputOf<3>&, double,
                                                         double, int, std::vector<Vec3>&);

}  // namespace sph::physics
