#pragma once
// The five-point Laplacian on an m x m grid with Dirichlet edges (4 on the diagonal, -1 to
// each grid neighbour): the model problem of the linear-solver tests.
#include <Eigen/Sparse>
#include <vector>

namespace sph::testing {

inline Eigen::SparseMatrix<double> five_point_laplacian(int m) {
  std::vector<Eigen::Triplet<double>> t;
  for (int y = 0; y < m; ++y)
    for (int x = 0; x < m; ++x) {
      const int i = y * m + x;
      t.emplace_back(i, i, 4.0);
      if (x > 0) t.emplace_back(i, i - 1, -1.0);
      if (x < m - 1) t.emplace_back(i, i + 1, -1.0);
      if (y > 0) t.emplace_back(i, i - m, -1.0);
      if (y < m - 1) t.emplace_back(i, i + m, -1.0);
    }
  Eigen::SparseMatrix<double> K(m * m, m * m);
  K.setFromTriplets(t.begin(), t.end());
  return K;
}

}  // namespace sph::testing
