#pragma once
// A symmetric sparse matrix as the linear solvers read it: compressed rows with both triangles
// stored, each row's columns sorted and its diagonal present (row i is the columns
// inner[outer[i] .. outer[i + 1])). A view: the caller owns the arrays, so that a matrix
// assembled every step into kept storage reaches the solvers without a copy or an allocation.
#include <Eigen/Sparse>
#include <vector>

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

// The row starts of a matrix over the particles numbered row[i] >= 0 (the unknowns, in
// increasing order of i), each row holding its diagonal and its pair neighbours that are
// unknowns; outer gets nu + 1 entries. With pair rows sorted by index the rows' columns then
// come out sorted as the caller fills them (the diagonal among its neighbours).
template <class PairList>
void unknown_row_starts(const PairList& pl, const std::vector<int>& row, int nu,
                        std::vector<int>& outer) {
  outer.resize(nu + 1);
  outer[0] = 0;
  const int n = static_cast<int>(row.size());
  for (int i = 0; i < n; ++i) {
    const int ri = row[i];
    if (ri < 0) continue;
    int c = 1;
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) c += row[pl.j[k]] >= 0;
    outer[ri + 1] = outer[ri] + c;
  }
}

}  // namespace sph::physics
