#pragma once
// Conjugate gradients preconditioned by the incomplete Cholesky factorisation without fill,
// IC(0) (Meijerink and van der Vorst 1977): the book's ICCG for the pressure Poisson equation
// (eqs. 2.45-2.50) and for the implicit viscous step. L keeps exactly the lower pattern of A,
// so the factorisation costs about (non-zeros per row)^2 per row and each sweep of the
// preconditioner reads L once, against Eigen's IncompleteCholesky (Lin and More 1999) that
// adds fill-in through linked lists and allocates at every factorisation. For the M-matrices
// these solvers see (positive diagonal, non-positive off-diagonal entries, diagonally
// dominant) IC(0) exists (Meijerink and van der Vorst); a pivot that is not positive makes
// factorize() return false and the solve falls back to the diagonal (Jacobi) preconditioner.
//
// A is a SymmetricRows view (physics/symmetric_rows.h). Storage survives between calls, so a
// time loop that solves a system of about the same size each step does not allocate.
//
// Large systems are cut into blocks of consecutive rows (at least `rows_per_block` each; one
// block below twice that). The factor is IC(0) in an order that numbers each block's rows
// that couple to no lower block first, block after block, and the separator (the rows that
// do) last: the blocks' parts of L are independent, so they factorise and sweep in parallel,
// and only the separator (a few rows along each cut) runs on one thread; no coupling is
// dropped. The dot products sum block by block in order. The blocks follow the system's size
// alone, so a solve gives the same bits on any number of threads; one block is the plain
// IC(0) in the given order, with serial sums.
#include <vector>

#include "sph/physics/symmetric_rows.h"

namespace sph::physics {

struct CgStats {
  int iterations = 0;      // matrix-vector products after the initial residual
  double residual = 0.0;   // relative residual |b - A x| / |b| (the recursive one)
  bool converged = false;
};

class ConjugateGradientIC0 {
 public:
  // Factorises A; false (and the diagonal preconditioner) when a pivot is not positive.
  bool factorize(const SymmetricRows& A);
  // Solves A x = b (n values each) from the guess in x, A as given to factorize. Converged
  // when the residual has fallen to `tolerance` |b|; b = 0 gives x = 0.
  CgStats solve(const SymmetricRows& A, const double* b, double* x, double tolerance,
                int max_iterations);
  // The same for `count` (1 to 3) right-hand sides b[0..count) in step: one sweep of A and
  // of L serves them all (the components of the implicit viscous step). Each one's
  // arithmetic is that of its own solve; the statistics are the worst over them.
  CgStats solve(const SymmetricRows& A, const double* const* b, double* const* x, int count,
                double tolerance, int max_iterations);
  bool factorised() const { return factorised_; }
  // Rows per block (default kRowsPerBlock); takes effect at the next factorize.
  void set_rows_per_block(int rows) { rows_per_block_ = rows > 0 ? rows : kRowsPerBlock; }
  int blocks() const { return static_cast<int>(block_.size()) - 1; }
  static constexpr int kRowsPerBlock = 20000;
  static constexpr int kMaxBlocks = 4;   // each cut costs iterations (10^6 particles in 62 blocks: +18 %)

 private:
  template <int C>
  CgStats run(const SymmetricRows& A, const double* const* b, double* const* x,
              double tolerance, int max_iterations);
  template <int C>
  void precondition(const double* r, double* z);
  template <int C>
  void forward(int lo, int hi, const double* r, double* z) const;
  template <int C>
  void backward(int lo, int hi, double* z) const;
  template <int C>
  double dot(const double* a, const double* b, int c);
  void order_rows(const SymmetricRows& A);
  void factorize_rows(const SymmetricRows* A, int lo, int hi, bool& ok);

  bool factorised_ = false;
  int rows_per_block_ = kRowsPerBlock;
  std::vector<int> block_;       // block b holds rows [block_[b], block_[b+1])
  std::vector<double> partial_;  // one partial sum per block
  std::vector<int> perm_, iperm_;  // factor's order -> unknown, and back (empty: one block)
  std::vector<int> segment_;     // the factor's order: block b's rows [segment_[b], segment_[b+1]), then the separator
  std::vector<char> separator_;
  std::vector<double> rp_, zp_;  // r and z in the factor's order
  std::vector<int> lstart_;      // row i of L strictly below the diagonal: [lstart_[i], lstart_[i+1])
  std::vector<int> lcol_;
  std::vector<double> lval_;
  std::vector<double> inv_diag_; // 1 / L_ii (or 1 / A_ii for the diagonal preconditioner)
  std::vector<double> work_;     // the row being factorised, dense (zero between rows)
  std::vector<double> r_, z_, p_, q_;   // C vectors interleaved
};

}  // namespace sph::physics
