// CG with BoomerAMG on the five-point Laplacian with Dirichlet edges: the solution of the
// incomplete-Cholesky CG within the tolerance, and iterations that do not grow with the size
// (the incomplete-Cholesky CG's roughly double with each halving of the spacing).
#include "sph/physics/pressure_solver_amg.h"

#include "tests/unit/support/five_point_laplacian.h"

#include <gtest/gtest.h>

#include <Eigen/IterativeLinearSolvers>
#include <cmath>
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

// I + K with K the Laplacian of viscosities 1 outside and `mu` inside the middle third of an
// n x n grid (a rigid block in a fluid), Jacobi-scaled by d (the implicit viscous step's form).
Eigen::SparseMatrix<double> stiff_inclusion(int n, double mu_in, Eigen::VectorXd& d) {
  const int N = n * n;
  std::vector<Eigen::Triplet<double>> t;
  auto mu = [&](int x, int y) {
    return (x > n / 3 && x < 2 * n / 3 && y > n / 3 && y < 2 * n / 3) ? mu_in : 1.0;
  };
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
  d = A.diagonal().cwiseSqrt().cwiseInverse();
  return d.asDiagonal() * A * d.asDiagonal();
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
  Eigen::VectorXd d;
  const Eigen::SparseMatrix<double> As = stiff_inclusion(n, 1e10, d);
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

namespace {

// The Laplacian with its coefficients varied smoothly by up to `amount` (a matrix one step of
// particle motion later).
Eigen::SparseMatrix<double> varied(const Eigen::SparseMatrix<double>& K, double amount) {
  Eigen::SparseMatrix<double> V = K;
  const int n = static_cast<int>(K.rows());
  Eigen::VectorXd diag = Eigen::VectorXd::Zero(n);
  for (int c = 0; c < n; ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(V, c); it; ++it)
      if (it.row() != it.col()) {
        const double s = 1.0 + amount * std::sin(0.37 * (it.row() + it.col()));
        it.valueRef() *= s;
        diag[c] -= it.value();
      }
  for (int c = 0; c < n; ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(V, c); it; ++it)
      if (it.row() == it.col()) it.valueRef() = diag[c] + 1e-3;
  return V;
}

}  // namespace

// A hierarchy built for one matrix preconditions the next (hypre smooths with the matrix of the
// solve): the same tolerance on the true residual, no new setup, and about the iterations of a
// fresh hierarchy.
TEST(AmgSolver, ReusedHierarchySolvesTheNextMatrix) {
  const auto K0 = varied(laplacian(80), 0.0), K1 = varied(laplacian(80), 0.1);
  const int N = 80 * 80;
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(N, -1.0, 2.0), x = Eigen::VectorXd::Zero(N);
  sph::physics::AmgSolver kept;
  kept.set_reuse(5);
  const auto first = amg_solve(kept, K0, b, x, 1e-8, 500);
  ASSERT_TRUE(first.converged);
  EXPECT_TRUE(first.setup);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(N);
  const auto reused = amg_solve(kept, K1, b, y, 1e-8, 500);
  ASSERT_TRUE(reused.converged);
  EXPECT_FALSE(reused.setup);
  EXPECT_EQ(kept.setups(), 1);
  EXPECT_LE((K1 * y - b).norm() / b.norm(), 1.01e-8);
  sph::physics::AmgSolver fresh;
  Eigen::VectorXd z = Eigen::VectorXd::Zero(N);
  const auto own = amg_solve(fresh, K1, b, z, 1e-8, 500);
  ASSERT_TRUE(own.converged);
  EXPECT_LE(reused.iterations, own.iterations + 3) << own.iterations;
  EXPECT_LE((y - z).norm() / z.norm(), 1e-6);
}

// A hierarchy serves its number of solves, and a change of size builds a new one.
TEST(AmgSolver, HierarchyRebuiltAfterItsSolvesAndOnANewSize) {
  sph::physics::AmgSolver amg;
  amg.set_reuse(2);
  std::vector<bool> setup;
  for (int k = 0; k < 5; ++k) {
    const auto K = varied(laplacian(30), 0.02 * k);
    Eigen::VectorXd b = Eigen::VectorXd::Ones(900), x = Eigen::VectorXd::Zero(900);
    const auto st = amg_solve(amg, K, b, x, 1e-8, 500);
    ASSERT_TRUE(st.converged);
    setup.push_back(st.setup);
  }
  EXPECT_EQ(setup, (std::vector<bool>{true, false, true, false, true}));
  const auto K = laplacian(31);
  Eigen::VectorXd b = Eigen::VectorXd::Ones(961), x = Eigen::VectorXd::Zero(961);
  EXPECT_TRUE(amg_solve(amg, K, b, x, 1e-8, 500).setup);
  EXPECT_EQ(amg.setups(), 4);
}

// A kept hierarchy that does not fit the new matrix at all (a rigid inclusion ten decades
// stiffer): the solve still reaches its tolerance, on a new hierarchy if it must.
TEST(AmgSolver, ReuseOnAVeryDifferentMatrixStillConverges) {
  const int n = 60, N = n * n;
  Eigen::VectorXd d0, d1;
  const auto K0 = stiff_inclusion(n, 1.0, d0), K1 = stiff_inclusion(n, 1e10, d1);
  sph::physics::AmgSolver amg;
  amg.set_reuse(10);
  Eigen::VectorXd b = d1.cwiseProduct(Eigen::VectorXd::Ones(N)), x = Eigen::VectorXd::Zero(N);
  ASSERT_TRUE(amg_solve(amg, K0, b, x, 1e-8, 500).converged);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(N);
  const auto st = amg_solve(amg, K1, b, y, 1e-8, 500);
  ASSERT_TRUE(st.converged) << st.iterations;
  EXPECT_LE((K1 * y - b).norm() / b.norm(), 1.01e-8);
}

// A system embedded in fixed slots (the rest identity rows) gives the solution of the plain
// system; a later system on other slots of the same count reuses the hierarchy and is right too.
TEST(AmgSolver, EmbeddedSystemGivesThePlainSolution) {
  const int n = 30, N = n * n, slots = 2 * N + 7;
  const auto K = laplacian(n);
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(N, 0.5, 1.5), plain = Eigen::VectorXd::Zero(N);
  sph::physics::AmgSolver one;
  ASSERT_TRUE(amg_solve(one, K, b, plain, 1e-10, 500).converged);
  sph::physics::AmgSolver amg;
  amg.set_reuse(3);
  for (int shift : {1, 5}) {
    std::vector<int> slot(N);
    for (int r = 0; r < N; ++r) slot[r] = 2 * r + shift;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(N);
    const auto st = amg.solve_embedded(sph::physics::rows_of(K), slot.data(), slots, b.data(),
                                       x.data(), 1e-10, 500);
    ASSERT_TRUE(st.converged) << shift;
    EXPECT_EQ(st.setup, shift == 1);
    EXPECT_LE((x - plain).norm() / plain.norm(), 1e-8) << shift;
  }
}
