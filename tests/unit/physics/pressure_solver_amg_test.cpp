// CG with BoomerAMG on the five-point Laplacian with Dirichlet edges: the solution of the
// incomplete-Cholesky CG within the tolerance, and iterations that do not grow with the size
// (the incomplete-Cholesky CG's roughly double with each halving of the spacing).
#include "sph/physics/pressure_solver_amg.h"

#include "tests/unit/support/five_point_laplacian.h"

#include <gtest/gtest.h>

#include <Eigen/IterativeLinearSolvers>
#include <vector>

namespace {

Eigen::SparseMatrix<double> laplacian(int n) { return sph::testing::five_point_laplacian(n); }

int iccg_iterations(const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                           Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::NaturalOrdering<int>>>
      cg;
  cg.setTolerance(1e-8);
  cg.compute(K);
  x = cg.solve(b);
  return static_cast<int>(cg.iterations());
}

// The solver on Eigen's types: the matrix's view and the vectors' storage.
sph::physics::AmgStats amg_solve(sph::physics::AmgSolver& amg, const Eigen::SparseMatrix<double>& K,
                                 const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                                 int max_iterations) {
  return amg.solve(sph::physics::rows_of(K), b.data(), x.data(), tolerance, max_iterations);
}

}  // namespace

TEST(AmgSolver, MatchesIccgWithIterationsIndependentOfSize) {
  sph::physics::AmgSolver amg;
  std::vector<int> amg_it, ic_it;
  for (int n : {40, 160}) {
    const auto K = laplacian(n);
    Eigen::VectorXd b = Eigen::VectorXd::Ones(n * n), x = Eigen::VectorXd::Zero(n * n), ref;
    const auto st = amg_solve(amg, K, b, x, 1e-8, 500);
    ASSERT_TRUE(st.converged) << n;
    EXPECT_LE(st.residual, 1e-8);
    EXPECT_LE((K * x - b).norm() / b.norm(), 1e-8 * 1.01);
    ic_it.push_back(iccg_iterations(K, b, ref));
    EXPECT_LE((x - ref).norm() / ref.norm(), 1e-6) << n;
    amg_it.push_back(st.iterations);
  }
  // 16 times the unknowns: multigrid within a few iterations of the small case, while the
  // incomplete-Cholesky CG needs at least twice as many.
  EXPECT_LE(amg_it[1], amg_it[0] + 4) << amg_it[0] << " -> " << amg_it[1];
  EXPECT_GE(ic_it[1], 2 * ic_it[0]) << ic_it[0] << " -> " << ic_it[1];
  EXPECT_LT(amg_it[1], ic_it[1] / 3);
}

TEST(AmgSolver, WarmStartAtTheSolutionTakesNoIteration) {
  sph::physics::AmgSolver amg;
  const auto K = laplacian(30);
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(900, -1.0, 1.0), x = Eigen::VectorXd::Zero(900);
  ASSERT_TRUE(amg_solve(amg, K, b, x, 1e-10, 200).converged);
  const auto again = amg_solve(amg, K, b, x, 1e-6, 200);
  EXPECT_TRUE(again.converged);
  EXPECT_LE(again.iterations, 1);
}

TEST(AmgSolver, EmptySystemIsSolved) {
  sph::physics::AmgSolver amg;
  Eigen::SparseMatrix<double> K(0, 0);
  Eigen::VectorXd b(0), x(0);
  EXPECT_TRUE(amg_solve(amg, K, b, x, 1e-6, 10).converged);
}

// The implicit viscous step's kind of system: I + dt K with viscosities jumping by ten decades
// between a rigid block and a fluid around it, Jacobi-scaled; several right-hand sides with
// one setup, each as the single-right-hand-side solve gives it.
TEST(AmgSolver, StiffJumpingCoefficientsAndSeveralRightHandSides) {
  const int n = 60, N = n * n;
  std::vector<Eigen::Triplet<double>> t;
  auto mu = [&](int x, int y) { return (x > 20 && x < 40 && y > 20 && y < 40) ? 1e10 : 1.0; };
  std::vector<double> diag(N, 1.0);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int i = y * n + x;
      const int nb[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[0] >= n || q[1] < 0 || q[1] >= n) continue;
        const double k = 0.5 * (mu(x, y) + mu(q[0], q[1]));
        t.emplace_back(i, q[1] * n + q[0], -k);
        diag[i] += k;
      }
    }
  for (int i = 0; i < N; ++i) t.emplace_back(i, i, diag[i]);
  Eigen::SparseMatrix<double> A(N, N);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd d = A.diagonal().cwiseSqrt().cwiseInverse();
  Eigen::SparseMatrix<double> As = d.asDiagonal() * A * d.asDiagonal();
  Eigen::VectorXd b[2] = {d.cwiseProduct(Eigen::VectorXd::Ones(N)),
                          d.cwiseProduct(Eigen::VectorXd::LinSpaced(N, -1.0, 2.0))};
  Eigen::VectorXd x[2] = {Eigen::VectorXd::Zero(N), Eigen::VectorXd::Zero(N)};
  sph::physics::AmgSolver amg;
  const double* bp[2] = {b[0].data(), b[1].data()};
  double* xp[2] = {x[0].data(), x[1].data()};
  const auto st = amg.solve(sph::physics::rows_of(As), bp, xp, 2, 1e-8, 500);
  ASSERT_TRUE(st.converged) << st.iterations << " iterations, residual " << st.residual;
  EXPECT_LT(st.iterations, 60);
  for (int q = 0; q < 2; ++q) {
    Eigen::VectorXd single = Eigen::VectorXd::Zero(N);
    ASSERT_TRUE(amg_solve(amg, As, b[q], single, 1e-8, 500).converged);
    EXPECT_LE((As * x[q] - b[q]).norm() / b[q].norm(), 1.01e-8) << q;
    EXPECT_LE((x[q] - single).norm() / single.norm(), 1e-6) << q;
  }
}
