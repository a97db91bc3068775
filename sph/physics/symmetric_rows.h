#pragma once
// A symmetric sparse matrix as the linear solvers read it: compressed rows with both triangles
// stored, each row's columns sorted and its diagonal present (row i is the columns
// inner[outer[i] .. outer[i + 1])). A view: the caller owns the arrays, so that a matrix
// assembled every step into kept storage reaches the solvers without a copy or an allocation.
#include <Eigen/Sparse>

namespace sph::physics {

struct SymmetricRows {
  int n = 0;
  const int* outer = nullptr;    // n + 1 entries
  const int* inner = nullptr;
  const double* value = nullptr;
};

// The view of a compressed Eigen matrix (symmetric: its columns are its rows).
inline SymmetricRows rows_of(const Eigen::SparseMatrix<double>& A) {
  return {static_cast<int>(A.cols()), A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr()};
}

}  // namespace sph::physics
