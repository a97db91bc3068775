// IC(0) conjugate gradients: the solution of a direct factorisation within the tolerance, the
// exact factor where Cholesky makes no fill (one iteration), fewer iterations than the
// diagonal preconditioner, the diagonal fallback where IC(0) breaks down on an SPD matrix
// (Kershaw 1978), and a zero right-hand side. In blocks (the separator ordering of large
// systems): the same solution in about the iterations of one block, the same bits on any
// number of threads, and the diagonal fallback when one block breaks down.
#include "sph/physics/conjugate_gradient_ic0.h"

#include "tests/unit/support/five_point_laplacian.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace {

using sph::physics::CgStats;
using sph::physics::ConjugateGradientIC0;
using sph::physics::rows_of;

// The solver on Eigen's types: the matrix's view and the vectors' storage.
CgStats solve(ConjugateGradientIC0& cg, const Eigen::SparseMatrix<double>& K,
              const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance, int iterations) {
  return cg.solve(rows_of(K), b.data(), x.data(), tolerance, iterations);
}

Eigen::SparseMatrix<double> from_triplets(int n, const std::vector<Eigen::Triplet<double>>& t) {
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(t.begin(), t.end());
  return K;
}

Eigen::SparseMatrix<double> laplacian(int m) { return sph::testing::five_point_laplacian(m); }

Eigen::VectorXd ramp(int n) {
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b[i] = 1.0 + 0.01 * (i % 17) - 0.003 * (i % 5);
  return b;
}

TEST(ConjugateGradientIC0, MatchesTheDirectSolutionOfTheLaplacian) {
  const Eigen::SparseMatrix<double> K = laplacian(40);
  const Eigen::VectorXd b = ramp(K.rows());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(K);
  const Eigen::VectorXd exact = ldlt.solve(b);
  ConjugateGradientIC0 cg;
  ASSERT_TRUE(cg.factorize(rows_of(K)));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(K.rows());
  const CgStats st = solve(cg, K, b, x, 1e-10, 1000);
  EXPECT_TRUE(st.converged);
  EXPECT_LT(st.residual, 1e-10);
  EXPECT_LT((K * x - b).norm() / b.norm(), 1e-9);   // the true residual, not the recursive one
  EXPECT_LT((x - exact).norm() / exact.norm(), 1e-8);
}

TEST(ConjugateGradientIC0, IsExactWhereCholeskyMakesNoFill) {
  // A tridiagonal SPD matrix: its Cholesky factor has the pattern of its lower triangle, so
  // IC(0) is the Cholesky factor and one iteration solves the system.
  const int n = 50;
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.5 + 0.1 * (i % 3));
    if (i > 0) t.emplace_back(i, i - 1, -1.0);
    if (i < n - 1) t.emplace_back(i, i + 1, -1.0);
  }
  const Eigen::SparseMatrix<double> K = from_triplets(n, t);
  ConjugateGradientIC0 cg;
  ASSERT_TRUE(cg.factorize(rows_of(K)));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  const CgStats st = solve(cg, K, ramp(n), x, 1e-12, 100);
  EXPECT_TRUE(st.converged);
  EXPECT_EQ(st.iterations, 1);
}

TEST(ConjugateGradientIC0, NeedsFewerIterationsThanTheDiagonalPreconditioner) {
  const Eigen::SparseMatrix<double> K = laplacian(60);
  const Eigen::VectorXd b = ramp(K.rows());
  ConjugateGradientIC0 ic;
  ASSERT_TRUE(ic.factorize(rows_of(K)));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(K.rows());
  const int ic_it = solve(ic, K, b, x, 1e-8, 2000).iterations;
  // Jacobi CG, written out, on the same system.
  Eigen::VectorXd y = Eigen::VectorXd::Zero(K.rows());
  Eigen::VectorXd r = b, z = r / 4.0, p = z;
  double rz = r.dot(z);
  int jac_it = 0;
  while (r.norm() > 1e-8 * b.norm() && jac_it < 2000) {
    const Eigen::VectorXd q = K * p;
    const double alpha = rz / p.dot(q);
    y += alpha * p;
    r -= alpha * q;
    z = r / 4.0;
    const double rz_new = r.dot(z);
    p = z + (rz_new / rz) * p;
    rz = rz_new;
    ++jac_it;
  }
  EXPECT_LT((x - y).norm() / y.norm(), 1e-6);
  EXPECT_LT(ic_it, 0.6 * jac_it) << "IC(0) " << ic_it << ", Jacobi " << jac_it;
}

TEST(ConjugateGradientIC0, FallsBackToTheDiagonalWhereIC0BreaksDown) {
  // Kershaw (1978): symmetric positive definite, but the IC(0) pivot of the last row is
  // negative.
  const double a[4][4] = {{3, -2, 0, 2}, {-2, 3, -2, 0}, {0, -2, 3, -2}, {2, 0, -2, 3}};
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (a[i][j] != 0) t.emplace_back(i, j, a[i][j]);
  const Eigen::SparseMatrix<double> K = from_triplets(4, t);
  ASSERT_EQ(Eigen::MatrixXd(K).llt().info(), Eigen::Success);  // SPD
  ConjugateGradientIC0 cg;
  EXPECT_FALSE(cg.factorize(rows_of(K)));
  EXPECT_FALSE(cg.factorised());
  Eigen::VectorXd b(4);
  b << 1, 2, 3, 4;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(4);
  const CgStats st = solve(cg, K, b, x, 1e-12, 100);
  EXPECT_TRUE(st.converged);
  EXPECT_LT((K * x - b).norm(), 1e-10 * b.norm());
}

TEST(ConjugateGradientIC0, SeveralRightHandSidesGiveTheirOwnSolvesBitForBit) {
  const Eigen::SparseMatrix<double> K = laplacian(30);
  const int n = K.rows();
  Eigen::VectorXd b[3] = {ramp(n), Eigen::VectorXd::Constant(n, -2.0), Eigen::VectorXd::Zero(n)};
  for (int i = 0; i < n; i += 7) b[2][i] = 1.0;   // converges in another number of steps
  ConjugateGradientIC0 cg;
  ASSERT_TRUE(cg.factorize(rows_of(K)));
  Eigen::VectorXd one[3], together[3];
  int worst = 0;
  for (int c = 0; c < 3; ++c) {
    one[c] = Eigen::VectorXd::Constant(n, 0.1 * c);
    together[c] = one[c];
    worst = std::max(worst, solve(cg, K, b[c], one[c], 1e-9, 500).iterations);
  }
  const double* bp[3] = {b[0].data(), b[1].data(), b[2].data()};
  double* xp[3] = {together[0].data(), together[1].data(), together[2].data()};
  const CgStats st = cg.solve(rows_of(K), bp, xp, 3, 1e-9, 500);
  EXPECT_TRUE(st.converged);
  EXPECT_EQ(st.iterations, worst);
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < n; ++i) ASSERT_EQ(one[c][i], together[c][i]) << "component " << c << " row " << i;
}

TEST(ConjugateGradientIC0, ZeroRightHandSideGivesZero) {
  const Eigen::SparseMatrix<double> K = laplacian(5);
  ConjugateGradientIC0 cg;
  cg.factorize(rows_of(K));
  Eigen::VectorXd x = Eigen::VectorXd::Constant(25, 3.0);
  const CgStats st = solve(cg, K, Eigen::VectorXd::Zero(25), x, 1e-8, 100);
  EXPECT_TRUE(st.converged);
  EXPECT_EQ(st.iterations, 0);
  EXPECT_EQ(x.norm(), 0.0);
}

TEST(ConjugateGradientIC0, BlocksGiveTheSolutionAndTheSameBitsOnAnyNumberOfThreads) {
  // A 60 x 60 grid in four blocks of 15 grid lines: each cut puts the first line of the
  // block above it into the separator (4 x 60 ... 3 x 60 rows), and the factor keeps every
  // coupling, so CG needs about the iterations of one block.
  const Eigen::SparseMatrix<double> K = laplacian(60);
  const int n = K.rows();
  const Eigen::VectorXd b = ramp(n);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(K);
  const Eigen::VectorXd exact = ldlt.solve(b);
  ConjugateGradientIC0 whole;
  ASSERT_TRUE(whole.factorize(rows_of(K)));
  EXPECT_EQ(whole.blocks(), 1);
  Eigen::VectorXd x1 = Eigen::VectorXd::Zero(n);
  const int one_block = solve(whole, K, b, x1, 1e-10, 1000).iterations;
  std::vector<Eigen::VectorXd> x;
  std::vector<int> iterations;
#ifdef _OPENMP
  const int saved = omp_get_max_threads();
  const std::vector<int> teams = {1, 2, 3};
#else
  const std::vector<int> teams = {1};
#endif
  for (int threads : teams) {
#ifdef _OPENMP
    omp_set_num_threads(threads);
#endif
    ConjugateGradientIC0 cg;
    cg.set_rows_per_block(n / 4);
    ASSERT_TRUE(cg.factorize(rows_of(K)));
    EXPECT_EQ(cg.blocks(), 4);
    x.push_back(Eigen::VectorXd::Zero(n));
    const CgStats st = solve(cg, K, b, x.back(), 1e-10, 1000);
    EXPECT_TRUE(st.converged);
    EXPECT_LT((K * x.back() - b).norm() / b.norm(), 1e-9);
    EXPECT_LT((x.back() - exact).norm() / exact.norm(), 1e-8);
    iterations.push_back(st.iterations);
  }
#ifdef _OPENMP
  omp_set_num_threads(saved);
#endif
  EXPECT_LE(iterations[0], 1.2 * one_block) << "blocks " << iterations[0] << ", one " << one_block;
  for (std::size_t t = 1; t < x.size(); ++t) {
    EXPECT_EQ(iterations[t], iterations[0]);
    for (int i = 0; i < n; ++i) ASSERT_EQ(x[t][i], x[0][i]) << teams[t] << " threads, row " << i;
  }
}

TEST(ConjugateGradientIC0, ABlockThatBreaksDownSendsTheSolveToTheDiagonal) {
  // Two blocks: a Laplacian's rows, then Kershaw's matrix (see above), uncoupled so that
  // the order stays as given; the second block's last pivot fails, so the whole solve takes the diagonal preconditioner
  // and still converges.
  const double a[4][4] = {{3, -2, 0, 2}, {-2, 3, -2, 0}, {0, -2, 3, -2}, {2, 0, -2, 3}};
  const Eigen::SparseMatrix<double> L = laplacian(2);
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < L.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(L, k); it; ++it)
      t.emplace_back(it.row(), it.col(), it.value());
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (a[i][j] != 0) t.emplace_back(4 + i, 4 + j, a[i][j]);
  const Eigen::SparseMatrix<double> K = from_triplets(8, t);
  ASSERT_EQ(Eigen::MatrixXd(K).llt().info(), Eigen::Success);  // SPD
  ConjugateGradientIC0 cg;
  cg.set_rows_per_block(4);
  EXPECT_FALSE(cg.factorize(rows_of(K)));
  EXPECT_EQ(cg.blocks(), 2);
  Eigen::VectorXd b(8);
  b << 1, 2, 3, 4, 5, 6, 7, 8;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(8);
  const CgStats st = solve(cg, K, b, x, 1e-12, 100);
  EXPECT_TRUE(st.converged);
  EXPECT_LT((K * x - b).norm(), 1e-10 * b.norm());
}

}  // namespace
