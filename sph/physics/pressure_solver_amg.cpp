#include "sph/physics/pressure_solver_amg.h"

#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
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

HYPRE_IJMatrix as_matrix(void* p) { return static_cast<HYPRE_IJMatrix>(p); }
HYPRE_IJVector as_vector(void* p) { return static_cast<HYPRE_IJVector>(p); }
HYPRE_Solver as_solver(void* p) { return static_cast<HYPRE_Solver>(p); }

// |b - K x| / |b| in K's own numbering: the check that the returned solution meets the
// tolerance (CG's recursive residual drifts from the true one on stiff systems).
double true_residual(const SymmetricRows& K, const double* b, const double* x) {
  double rr = 0.0, bb = 0.0;
  for (int r = 0; r < K.n; ++r) {
    double a = b[r];
    for (int k = K.outer[r]; k < K.outer[r + 1]; ++k) a -= K.value[k] * x[K.inner[k]];
    rr += a * a;
    bb += b[r] * b[r];
  }
  return bb > 0 ? std::sqrt(rr / bb) : std::sqrt(rr);
}

}  // namespace

struct AmgSolver::Work {
  std::vector<HYPRE_BigInt> rows;   // slot of each row of K
  std::vector<HYPRE_BigInt> cols;   // slot of each entry's column
  std::vector<HYPRE_Int> sizes;     // entries per row of K
  std::vector<HYPRE_BigInt> free;   // the identity slots
  std::vector<HYPRE_Int> ones_int;
  std::vector<double> ones;
  std::vector<HYPRE_Int> slot_sizes;  // entries per slot
  std::vector<double> start;          // the warm start, for a second attempt
};

AmgSolver::AmgSolver() : work_(std::make_unique<Work>()) {}

AmgSolver::~AmgSolver() { release(); }

void AmgSolver::release() {
  if (pcg_) HYPRE_ParCSRPCGDestroy(as_solver(pcg_));
  if (amg_) HYPRE_BoomerAMGDestroy(as_solver(amg_));
  if (matrix_) HYPRE_IJMatrixDestroy(as_matrix(matrix_));
  if (rhs_) HYPRE_IJVectorDestroy(as_vector(rhs_));
  if (sol_) HYPRE_IJVectorDestroy(as_vector(sol_));
  matrix_ = rhs_ = sol_ = pcg_ = amg_ = nullptr;
  slots_ = -1;
  stale_ = true;
}

AmgStats AmgSolver::solve(const SymmetricRows& K, const double* b, double* x, double tolerance,
                          int max_iterations) {
  return run(K, nullptr, K.n, &b, &x, 1, tolerance, max_iterations);
}

AmgStats AmgSolver::solve(const SymmetricRows& K, const double* const* b, double* const* x,
                          int count, double tolerance, int max_iterations) {
  return run(K, nullptr, K.n, b, x, count, tolerance, max_iterations);
}

AmgStats AmgSolver::solve_embedded(const SymmetricRows& K, const int* slot, int slots,
                                   const double* b, double* x, double tolerance,
                                   int max_iterations) {
  return run(K, slot, slots, &b, &x, 1, tolerance, max_iterations);
}

// The matrix of this solve in hypre's form, replacing the last one (the hierarchy, if kept,
// does not hold it: hypre's V-cycle takes the finest matrix from the solve's argument).
void AmgSolver::assemble(const SymmetricRows& K, const int* slot, int slots) {
  Work& w = *work_;
  const int n = K.n;
  const int nonzeros = K.outer[n];
  w.rows.resize(n);
  w.sizes.resize(n);
  w.cols.resize(nonzeros);
  for (int r = 0; r < n; ++r) {
    w.rows[r] = slot ? slot[r] : r;
    w.sizes[r] = static_cast<HYPRE_Int>(K.outer[r + 1] - K.outer[r]);
  }
  for (int k = 0; k < nonzeros; ++k) w.cols[k] = slot ? slot[K.inner[k]] : K.inner[k];
  w.slot_sizes.assign(slots, 1);
  w.free.clear();
  {
    int r = 0;
    for (int s = 0; s < slots; ++s) {
      if (r < n && w.rows[r] == s) {
        w.slot_sizes[s] = w.sizes[r++];
      } else {
        w.free.push_back(s);
      }
    }
  }
  w.ones.assign(w.free.size(), 1.0);
  w.ones_int.assign(w.free.size(), 1);

  if (matrix_) HYPRE_IJMatrixDestroy(as_matrix(matrix_));
  HYPRE_IJMatrix A;
  HYPRE_IJMatrixCreate(MPI_COMM_WORLD, 0, slots - 1, 0, slots - 1, &A);
  HYPRE_IJMatrixSetObjectType(A, HYPRE_PARCSR);
  HYPRE_IJMatrixSetRowSizes(A, w.slot_sizes.data());
  HYPRE_IJMatrixInitialize(A);
  HYPRE_IJMatrixSetValues(A, static_cast<HYPRE_Int>(n), w.sizes.data(), w.rows.data(),
                          w.cols.data(), K.value);
  if (!w.free.empty())
    HYPRE_IJMatrixSetValues(A, static_cast<HYPRE_Int>(w.free.size()), w.ones_int.data(),
                            w.free.data(), w.free.data(), w.ones.data());
  HYPRE_IJMatrixAssemble(A);
  matrix_ = A;

  if (slots != slots_) {  // vectors of the system's size, zero in the identity slots
    if (rhs_) HYPRE_IJVectorDestroy(as_vector(rhs_));
    if (sol_) HYPRE_IJVectorDestroy(as_vector(sol_));
    for (void** v : {&rhs_, &sol_}) {
      HYPRE_IJVector u;
      HYPRE_IJVectorCreate(MPI_COMM_WORLD, 0, slots - 1, &u);
      HYPRE_IJVectorSetObjectType(u, HYPRE_PARCSR);
      HYPRE_IJVectorInitialize(u);
      HYPRE_IJVectorAssemble(u);
      *v = u;
    }
    stale_ = true;
  }
}

// A new BoomerAMG hierarchy (and its CG) for the matrix just assembled.
void AmgSolver::build_hierarchy(double tolerance, int max_iterations) {
  if (pcg_) HYPRE_ParCSRPCGDestroy(as_solver(pcg_));
  if (amg_) HYPRE_BoomerAMGDestroy(as_solver(amg_));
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
  HYPRE_ParCSRMatrix pA;
  HYPRE_ParVector pb, px;
  HYPRE_IJMatrixGetObject(as_matrix(matrix_), reinterpret_cast<void**>(&pA));
  HYPRE_IJVectorGetObject(as_vector(rhs_), reinterpret_cast<void**>(&pb));
  HYPRE_IJVectorGetObject(as_vector(sol_), reinterpret_cast<void**>(&px));
  HYPRE_ParCSRPCGSetup(pcg, pA, pb, px);
  pcg_ = pcg;
  amg_ = amg;
  age_ = 0;
  stale_ = false;
  ++setups_;
}

AmgStats AmgSolver::run(const SymmetricRows& K, const int* slot, int slots,
                        const double* const* b, double* const* x, int count, double tolerance,
                        int max_iterations) {
  ensure_mpi();
  AmgStats st;
  if (K.n == 0) {
    st.converged = true;
    return st;
  }
  assemble(K, slot, slots);
  slots_ = slots;
  const bool reuse = !stale_ && pcg_ && age_ < reuse_;
  if (!reuse) build_hierarchy(tolerance, max_iterations);
  st.setup = !reuse;
  Work& w = *work_;
  const HYPRE_Int n = static_cast<HYPRE_Int>(K.n);
  HYPRE_ParCSRMatrix pA;
  HYPRE_ParVector pb, px;
  HYPRE_IJMatrixGetObject(as_matrix(matrix_), reinterpret_cast<void**>(&pA));
  HYPRE_IJVectorGetObject(as_vector(rhs_), reinterpret_cast<void**>(&pb));
  HYPRE_IJVectorGetObject(as_vector(sol_), reinterpret_cast<void**>(&px));
  HYPRE_PCGSetTol(as_solver(pcg_), tolerance);
  HYPRE_PCGSetMaxIter(as_solver(pcg_), max_iterations);
  st.converged = true;
  for (int q = 0; q < count; ++q) {
    HYPRE_ParVectorSetConstantValues(pb, 0.0);
    HYPRE_ParVectorSetConstantValues(px, 0.0);
    HYPRE_IJVectorSetValues(as_vector(rhs_), n, w.rows.data(), b[q]);
    HYPRE_IJVectorSetValues(as_vector(sol_), n, w.rows.data(), x[q]);
    w.start.assign(x[q], x[q] + K.n);
    HYPRE_Int it = 0;
    double res = 0.0;
    // One CG solve from the warm start; converged on the true residual of K.
    auto attempt = [&] {
      const HYPRE_Int failed = HYPRE_ParCSRPCGSolve(as_solver(pcg_), pA, pb, px);
      HYPRE_PCGGetNumIterations(as_solver(pcg_), &it);
      HYPRE_ClearAllErrors();
      HYPRE_IJVectorGetValues(as_vector(sol_), n, w.rows.data(), x[q]);
      res = true_residual(K, b[q], x[q]);
      return !failed && res <= 1.01 * tolerance && it < max_iterations;
    };
    bool ok = attempt();
    if (!ok && !st.setup) {
      // The kept hierarchy no longer serves: a new one, and the solve again from the warm start.
      build_hierarchy(tolerance, max_iterations);
      st.setup = true;
      std::copy(w.start.begin(), w.start.end(), x[q]);
      HYPRE_ParVectorSetConstantValues(px, 0.0);
      HYPRE_IJVectorSetValues(as_vector(sol_), n, w.rows.data(), x[q]);
      ok = attempt();
    }
    st.iterations = std::max(st.iterations, static_cast<int>(it));
    st.residual = std::max(st.residual, static_cast<double>(res));
    st.converged = st.converged && ok;
  }
  if (st.setup) {
    first_iterations_ = st.iterations;
  } else if (st.iterations > first_iterations_ + std::max(2, first_iterations_ / 2)) {
    stale_ = true;  // grown by half: the next solve builds a new hierarchy
  }
  ++age_;
  return st;
}

}  // namespace sph::physics
