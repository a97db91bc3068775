#include "sph/physics/viscosity_implicit.h"

#include "sph/physics/pressure_solver_amg.h"
#include "sph/physics/conjugate_gradient_ic0.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

#include "sph/neighbors/parallel_threshold.h"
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
// The iterative path's budget (2D): an IC(0) iteration on these rows costs about a sixtieth
// of a factorisation (Hamada's box, 2,336 unknowns).
constexpr int kIterativeBudget = 60;
// Solves that go straight to the factorisation after the budget was exhausted once.
constexpr int kDirectStreak = 20;

// d = diag(A)^-1/2: D^-1/2 A D^-1/2 has a unit diagonal.
Eigen::VectorXd jacobi_scale(const SymmetricRows& A) {
  Eigen::VectorXd d(A.n);
  for (int i = 0; i < A.n; ++i) {
    double a = 0.0;
    for (int k = A.outer[i]; k < A.outer[i + 1]; ++k)
      if (A.inner[k] == i) a = A.value[k];
    d[i] = 1.0 / std::sqrt(a);
  }
  return d;
}
// -dt m_i K_ij >= 0 for pair k of particle i: the coefficient of (u_i - u_j) on the left-hand
// side, with the Morris coefficients K_ij of viscosity_morris.
template <int D>
double pair_coefficient(const ViscosityInputOf<D>& in, int i, int k, double dt, double eta2) {
  const ParticleSetOf<D>& s = in.particles;
  const neighbors::PairListOf<Vec<D>>& pl = in.pairs;
  const int j = pl.j[k];
  const double f = dot(pl.rij[k], pl.gradW[k]) / (pl.r[k] * pl.r[k] + eta2);
  return -dt * s.m[i] * s.m[j] * pair_viscosity(in, i, j) / (in.rho[i] * in.rho[j]) * f;
}
}  // namespace

template <int D>
void ImplicitViscousSolver<D>::assemble_components(const ViscosityInputOf<D>& in, double dt,
                                                   const std::vector<Vec<D>>& u, int nu) {
  using V = Vec<D>;
  const ParticleSetOf<D>& s = in.particles;
  const neighbors::PairListOf<V>& pl = in.pairs;
  const std::vector<int>& row = row_;
  const int n = s.size();
  const double eta2 = 0.01 * in.h * in.h;
  // The matrix in compressed columns, assembled in place: it is symmetric, so column ri
  // holds particle i's row; pair rows are sorted by index and the unknown numbering is
  // monotone, so each column comes out sorted with the diagonal placed among its neighbours
  // (the arrays setFromTriplets would give).
  unknown_row_starts(pl, row, nu, outer_);
  int* outer = outer_.data();
  inner_.resize(outer[nu]);
  value_.resize(outer[nu]);
  int* inner = inner_.data();
  double* value = value_.data();
  double* b[D];
  double* sol[D];
  for (int a = 0; a < D; ++a) {
    b_[a].resize(nu);
    sol_[a].resize(nu);
    b[a] = b_[a].data();
    sol[a] = sol_[a].data();
  }
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    const int ri = row[i];
    if (ri < 0) continue;
    double diag = s.m[i];
    V rhs = u[i] * s.m[i];
    int t = outer[ri];
    int tdiag = -1;
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      const int j = pl.j[k];
      if (!in.viscous_walls && s.is_boundary(j)) continue;
      const double c = pair_coefficient(in, i, k, dt, eta2);
      if (s.is_boundary(j)) {
        const double beta = noslip_factor(s, j, s.x[i], in.dx, in.beta_max);
        diag += c * beta;
        rhs += s.v[j] * (c * beta);
      } else {
        diag += c;
        const int rj = row[j];
        if (tdiag < 0 && rj > ri) tdiag = t++;
        inner[t] = rj;
        value[t] = -c;
        ++t;
      }
    }
    if (tdiag < 0) tdiag = t++;
    if (in.drag && in.drag->k[i] > 0) {
      // Coulomb wall drag (wall_friction_coulomb.h), implicit: m_i du/dt = -k_i (u_i - v_wall).
      const double kd = dt * in.drag->impulse_factor * in.drag->k[i];
      diag += kd;
      rhs += in.drag->v_wall[i] * kd;
    }
    inner[tdiag] = ri;
    value[tdiag] = diag;
    for (int a = 0; a < D; ++a) {
      b[a][ri] = rhs[a];
      sol[a][ri] = u[i][a];   // the guess of the iterative solvers
    }
  }
}

template <int D>
void ImplicitViscousSolver<D>::assemble_coupled(const ViscosityInputOf<D>& in, double dt,
                                                const std::vector<Vec<D>>& u, int nu) {
  using V = Vec<D>;
  const ParticleSetOf<D>& s = in.particles;
  const neighbors::PairListOf<V>& pl = in.pairs;
  const std::vector<int>& row = row_;
  const int n = s.size();
  const double eta2 = 0.01 * in.h * in.h;
  // Unknown D ri + a is component a of particle row ri; its row holds the D columns of its own
  // block and of every neighbour's, in increasing order (the blocks as the rows of the
  // component matrix above).
  std::vector<int>& starts = starts_;
  unknown_row_starts(pl, row, nu, starts);
  const int nn = D * nu;
  outer_.resize(nn + 1);
  for (int ri = 0; ri < nu; ++ri)
    for (int a = 0; a < D; ++a) outer_[D * ri + a] = D * D * starts[ri] + a * D * (starts[ri + 1] - starts[ri]);
  outer_[nn] = D * D * starts[nu];
  int* outer = outer_.data();
  inner_.resize(outer[nn]);
  value_.resize(outer[nn]);
  int* inner = inner_.data();
  double* value = value_.data();
  b_[0].resize(nn);
  sol_[0].resize(nn);
  double* b = b_[0].data();
  double* sol = sol_[0].data();
  const double central_factor = D + 2;
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    const int ri = row[i];
    if (ri < 0) continue;
    double dblock[D][D] = {};
    for (int a = 0; a < D; ++a) dblock[a][a] = s.m[i];
    V rhs = u[i] * s.m[i];
    int t = 0;   // block position in the row
    int tdiag = -1;
    auto put = [&](int blk, int col, const double (&e)[D][D], double sign) {
      for (int a = 0; a < D; ++a) {
        const int base = outer[D * ri + a] + blk * D;
        for (int c = 0; c < D; ++c) {
          inner[base + c] = D * col + c;
          value[base + c] = sign * e[a][c];
        }
      }
    };
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      const int j = pl.j[k];
      if (!in.viscous_walls && s.is_boundary(j)) continue;
      const double c = pair_coefficient(in, i, k, dt, eta2);
      if (s.is_boundary(j)) {
        // Wall pairs keep the Morris form (viscosity_morris.h).
        const double beta = noslip_factor(s, j, s.x[i], in.dx, in.beta_max);
        for (int a = 0; a < D; ++a) dblock[a][a] += c * beta;
        rhs += s.v[j] * (c * beta);
      } else {
        double e[D][D];
        const double cc = c * central_factor / (pl.r[k] * pl.r[k]);
        for (int a = 0; a < D; ++a)
          for (int b2 = 0; b2 < D; ++b2) e[a][b2] = cc * pl.rij[k][a] * pl.rij[k][b2];
        for (int a = 0; a < D; ++a)
          for (int b2 = 0; b2 < D; ++b2) dblock[a][b2] += e[a][b2];
        const int rj = row[j];
        if (tdiag < 0 && rj > ri) tdiag = t++;
        put(t, rj, e, -1.0);
        ++t;
      }
    }
    if (tdiag < 0) tdiag = t++;
    if (in.drag && in.drag->k[i] > 0) {
      const double kd = dt * in.drag->impulse_factor * in.drag->k[i];
      for (int a = 0; a < D; ++a) dblock[a][a] += kd;
      rhs += in.drag->v_wall[i] * kd;
    }
    put(tdiag, ri, dblock, 1.0);
    for (int a = 0; a < D; ++a) {
      b[D * ri + a] = rhs[a];
      sol[D * ri + a] = u[i][a];
    }
  }
}

template <int D>
ImplicitViscosityStats ImplicitViscousSolver<D>::step(const ViscosityInputOf<D>& in, double dt,
                                                      double tolerance, int max_iterations,
                                                      std::vector<Vec<D>>& u) {
  const ParticleSetOf<D>& s = in.particles;
  const int n = s.size();
  std::vector<int>& row = row_;
  row.assign(n, -1);
  int nu = 0;
  for (int i = 0; i < n; ++i)
    if (!s.is_boundary(i)) row[i] = nu++;
  ImplicitViscosityStats st;
  if (nu == 0) return st;

  // The Morris form: one matrix over the particles, solved for each component (nrhs = D).
  // The central form: one matrix over the D nu components, one right-hand side.
  int nn = nu, nrhs = D;
  const bool coupled = in.central;
  if (coupled) {
    assemble_coupled(in, dt, u, nu);
    nn = D * nu;
    nrhs = 1;
  } else {
    assemble_components(in, dt, u, nu);
  }
  int* outer = outer_.data();
  int* inner = inner_.data();
  double* value = value_.data();
  double* b[D];
  double* sol[D];
  for (int a = 0; a < nrhs; ++a) {
    b[a] = b_[a].data();
    sol[a] = sol_[a].data();
  }
  const SymmetricRows K{nn, outer, inner, value};
  const Eigen::Map<const Eigen::SparseMatrix<double>> A(nn, nn, outer[nn], outer, inner, value);
  bool solved = false;
  if (in.amg) {
    // CG with BoomerAMG on the Jacobi-scaled system (unit diagonal: the cap's ten decades of
    // viscosity become the off-diagonal spread, which the algebraic coarsening follows); one
    // setup serves the components. Not converged: the solvers below take over.
    const Eigen::VectorXd d = jacobi_scale(K);
    Eigen::SparseMatrix<double> As = d.asDiagonal() * A * d.asDiagonal();
    Eigen::VectorXd bs[D], ys[D];
    const double* bp[D];
    double* yp[D];
    for (int a = 0; a < nrhs; ++a) {
      bs[a] = d.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(b[a], nn));
      ys[a] = Eigen::Map<const Eigen::VectorXd>(sol[a], nn).cwiseQuotient(d);
      bp[a] = bs[a].data();
      yp[a] = ys[a].data();
    }
    amg_.set_reuse(in.amg_reuse);
    const AmgStats a = amg_.solve(rows_of(As), bp, yp, nrhs, tolerance, max_iterations);
    st.amg_setup = a.setup;
    if (a.converged) {
      for (int c = 0; c < nrhs; ++c) Eigen::Map<Eigen::VectorXd>(sol[c], nn) = d.cwiseProduct(ys[c]);
      st.iterations = a.iterations;
      st.residual = a.residual;
      st.converged = true;
      solved = true;
    }
  }
  if (!solved && D == 2 && direct_left_ > 0) {
    --direct_left_;
  } else if (!solved) {
    // IC(0) CG from the current velocities, on the budget (see the header). The factor is
    // invariant under the symmetric scaling of the matrix, so it is taken unscaled. In 3D it
    // runs to convergence, before Eigen's incomplete Cholesky below, whose fill costs more
    // than IC(0)'s extra iterations: the 3D block of data/slope-runout-3d 17.2 -> 13.2 s with
    // the Morris form (the same runout to 6 digits), 266 -> 40 s with the central form (9
    // entries per pair).
    cg_.factorize(K);
    const int budget = D == 2 && nn <= kDirectLimit ? std::min(max_iterations, kIterativeBudget)
                                                     : max_iterations;
    const CgStats c = cg_.solve(K, b, sol, nrhs, tolerance, budget);
    if (c.converged) {
      solved = true;
      st.iterations = c.iterations;
      st.residual = c.residual;
      st.converged = true;
    } else if (D == 3) {
      // the scaled ICCG below, from the guess
    } else if (nn <= kDirectLimit) {
      direct_left_ = kDirectStreak;   // the factorisation below solves from scratch
    } else {
      solved = true;   // no factorisation at this size: the iterative result stands
      st.iterations = c.iterations;
      st.residual = c.residual;
      st.converged = false;
    }
  }
  if (!solved && nn <= kDirectLimit && D == 2) {
    // Sparse Cholesky (LDL^T, AMD ordering): its cost does not depend on the conditioning,
    // which the Bingham cap makes extreme (see the header); one factorisation serves both
    // velocity components.
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
    if (ldlt.info() == Eigen::Success) {
      solved = true;
      for (int a = 0; a < nrhs; ++a) {
        Eigen::Map<Eigen::VectorXd> x(sol[a], nn);
        x = ldlt.solve(Eigen::Map<const Eigen::VectorXd>(b[a], nn));
        solved = solved && ldlt.info() == Eigen::Success && x.allFinite();
      }
      if (solved) {
        st.iterations = 1;
        st.residual = 0.0;
        for (int a = 0; a < nrhs; ++a) {
          const Eigen::Map<const Eigen::VectorXd> x(sol[a], nn), ba(b[a], nn);
          st.residual = std::max(st.residual, (A * x - ba).norm() / std::max(ba.norm(), 1e-300));
        }
        st.converged = true;
        st.direct = true;
      }
    }
  }
  if (!solved) {
    // Conjugate gradients on the Jacobi-scaled system: the scaling D^-1/2 A D^-1/2 makes
    // the diagonal one, so the incomplete Cholesky of the scaled matrix needs no shift.
    const Eigen::VectorXd d = jacobi_scale(K);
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
    for (int a = 0; a < nrhs; ++a) {
      const Eigen::VectorXd x0 = Eigen::Map<const Eigen::VectorXd>(sol[a], nn);
      Eigen::VectorXd x;
      solve(Eigen::Map<const Eigen::VectorXd>(b[a], nn), x0, x);
      Eigen::Map<Eigen::VectorXd>(sol[a], nn) = x;
    }
  }
  for (int i = 0; i < n; ++i)
    if (row[i] >= 0)
      for (int a = 0; a < D; ++a)
        u[i][a] = coupled ? sol[0][D * row[i] + a] : sol[a][row[i]];
  return st;
}

template <int D>
ImplicitViscosityStats implicit_viscous_step(const ViscosityInputOf<D>& in, double dt,
                                             double tolerance, int max_iterations,
                                             std::vector<Vec<D>>& u) {
  ImplicitViscousSolver<D> solver;
  return solver.step(in, dt, tolerance, max_iterations, u);
}

template class ImplicitViscousSolver<2>;
template class ImplicitViscousSolver<3>;
template ImplicitViscosityStats implicit_viscous_step<2>(const ViscosityInputOf<2>&, double,
                                                         double, int, std::vector<Vec2>&);
template ImplicitViscosityStats implicit_viscous_step<3>(const ViscosityInputOf<3>&, double,
                                                         double, int, std::vector<Vec3>&);

}  // namespace sph::physics
