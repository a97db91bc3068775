#include "sph/physics/pressure_solver_amg.h"

#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <vector>

namespace sph::physics {

namespace {

// MPI for hypre, once per process: initialised on the first solve, finalised at exit.
void ensure_mpi() {
  int up = 0;
  MPI_Initialized(&up);
  if (up) return;
  MPI_Init(nullptr, nullptr);
  std::atexit([] {
    int done = 0;
    MPI_Finalized(&done);
    if (!done) MPI_Finalize();
  });
}

}  // namespace

AmgSolver::~AmgSolver() { release(); }

void AmgSolver::release() {
  if (matrix_) HYPRE_IJMatrixDestroy(static_cast<HYPRE_IJMatrix>(matrix_));
  if (rhs_) HYPRE_IJVectorDestroy(static_cast<HYPRE_IJVector>(rhs_));
  if (sol_) HYPRE_IJVectorDestroy(static_cast<HYPRE_IJVector>(sol_));
  matrix_ = rhs_ = sol_ = nullptr;
}

AmgStats AmgSolver::solve(const SymmetricRows& K, const double* b, double* x, double tolerance,
                          int max_iterations) {
  return solve(K, &b, &x, 1, tolerance, max_iterations);
}

AmgStats AmgSolver::solve(const SymmetricRows& K, const double* const* b, double* const* x,
                          int count, double tolerance, int max_iterations) {
  ensure_mpi();
  release();
  AmgStats st;
  const HYPRE_BigInt n = static_cast<HYPRE_BigInt>(K.n);
  if (n == 0) {
    st.converged = true;
    return st;
  }
  HYPRE_IJMatrix A;
  HYPRE_IJMatrixCreate(MPI_COMM_WORLD, 0, n - 1, 0, n - 1, &A);
  HYPRE_IJMatrixSetObjectType(A, HYPRE_PARCSR);
  std::vector<HYPRE_Int> sizes(static_cast<std::size_t>(n));
  for (HYPRE_BigInt c = 0; c < n; ++c)
    sizes[c] = static_cast<HYPRE_Int>(K.outer[c + 1] - K.outer[c]);
  HYPRE_IJMatrixSetRowSizes(A, sizes.data());
  HYPRE_IJMatrixInitialize(A);
  const int nonzeros = K.outer[n];
  std::vector<HYPRE_BigInt> rows(static_cast<std::size_t>(n)), cols(nonzeros);
  std::iota(rows.begin(), rows.end(), HYPRE_BigInt{0});
  for (int k = 0; k < nonzeros; ++k) cols[k] = K.inner[k];
  HYPRE_IJMatrixSetValues(A, static_cast<HYPRE_Int>(n), sizes.data(), rows.data(), cols.data(),
                          K.value);
  HYPRE_IJMatrixAssemble(A);
  matrix_ = A;

  auto vector = [&](const double* values) {
    HYPRE_IJVector v;
    HYPRE_IJVectorCreate(MPI_COMM_WORLD, 0, n - 1, &v);
    HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(v);
    HYPRE_IJVectorSetValues(v, static_cast<HYPRE_Int>(n), rows.data(), values);
    HYPRE_IJVectorAssemble(v);
    return v;
  };
  HYPRE_IJVector bv = vector(b[0]), xv = vector(x[0]);
  rhs_ = bv;
  sol_ = xv;
  HYPRE_ParCSRMatrix pA;
  HYPRE_ParVector pb, px;
  HYPRE_IJMatrixGetObject(A, reinterpret_cast<void**>(&pA));
  HYPRE_IJVectorGetObject(bv, reinterpret_cast<void**>(&pb));
  HYPRE_IJVectorGetObject(xv, reinterpret_cast<void**>(&px));

  HYPRE_Solver pcg, amg;
  HYPRE_ParCSRPCGCreate(MPI_COMM_WORLD, &pcg);
  HYPRE_PCGSetTol(pcg, tolerance);  // relative residual in the two-norm, as Eigen's CG
  HYPRE_PCGSetTwoNorm(pcg, 1);
  HYPRE_PCGSetMaxIter(pcg, max_iterations);
  HYPRE_BoomerAMGCreate(&amg);
  HYPRE_BoomerAMGSetMaxIter(amg, 1);  // one V-cycle per CG iteration
  HYPRE_BoomerAMGSetTol(amg, 0.0);
  HYPRE_BoomerAMGSetCoarsenType(amg, 8);      // PMIS
  HYPRE_BoomerAMGSetInterpType(amg, 6);       // extended+i, the usual partner of PMIS
  HYPRE_BoomerAMGSetRelaxType(amg, 6);        // symmetric hybrid Gauss-Seidel: keeps CG's symmetry
  HYPRE_BoomerAMGSetStrongThreshold(amg, 0.25);  // the 2D value of the hypre manual
  HYPRE_BoomerAMGSetPrintLevel(amg, 0);
  HYPRE_PCGSetPrecond(pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                      reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg);
  HYPRE_ParCSRPCGSetup(pcg, pA, pb, px);
  st.converged = true;
  for (int q = 0; q < count; ++q) {
    if (q > 0) {  // the next right-hand side and warm start into the same vectors
      HYPRE_IJVectorSetValues(bv, static_cast<HYPRE_Int>(n), rows.data(), b[q]);
      HYPRE_IJVectorSetValues(xv, static_cast<HYPRE_Int>(n), rows.data(), x[q]);
    }
    const HYPRE_Int failed = HYPRE_ParCSRPCGSolve(pcg, pA, pb, px);
    HYPRE_Int it = 0;
    HYPRE_Real res = 0.0;
    HYPRE_PCGGetNumIterations(pcg, &it);
    HYPRE_PCGGetFinalRelativeResidualNorm(pcg, &res);
    HYPRE_ClearAllErrors();
    HYPRE_IJVectorGetValues(xv, static_cast<HYPRE_Int>(n), rows.data(), x[q]);
    st.iterations = std::max(st.iterations, static_cast<int>(it));
    st.residual = std::max(st.residual, static_cast<double>(res));
    st.converged = st.converged && !failed && res <= tolerance && it < max_iterations;
  }
  HYPRE_BoomerAMGDestroy(amg);
  HYPRE_ParCSRPCGDestroy(pcg);
  return st;
}

}  // namespace sph::physics
