#include "sph/physics/density_summation.h"

#include <stdexcept>

#include <cmath>
#include <variant>

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

template <class V>
void density_summation(const neighbors::PairListOf<V>& pl, const std::vector<double>& m,
                       std::vector<double>& rho) {
  const int n = pl.size();
  rho.resize(n);
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    double s = m[i] * pl.W0;
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) s += m[pl.j[k]] * pl.W[k];
    rho[i] = s;
  }
}

template void density_summation(const neighbors::PairListOf<Vec2>&, const std::vector<double>&,
                                std::vector<double>&);
template void density_summation(const neighbors::PairListOf<Vec3>&, const std::vector<double>&,
                                std::vector<double>&);

template <class V>
void density_summation_among(const neighbors::PairListOf<V>& pl, const std::vector<double>& m,
                             const std::vector<char>& among, std::vector<double>& rho) {
  const int n = pl.size();
  rho.resize(n);
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    if (!among[i]) continue;
    double s = m[i] * pl.W0;
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k)
      if (among[pl.j[k]]) s += m[pl.j[k]] * pl.W[k];
    rho[i] = s;
  }
}

template void density_summation_among(const neighbors::PairListOf<Vec2>&, const std::vector<double>&,
                                      const std::vector<char>&, std::vector<double>&);
template void density_summation_among(const neighbors::PairListOf<Vec3>&, const std::vector<double>&,
                                      const std::vector<char>&, std::vector<double>&);

template <class V>
void density_summation_normalised(const neighbors::PairListOf<V>& pl,
                                  const std::vector<double>& m,
                                  const std::vector<double>& rho_old, std::vector<double>& rho) {
  const int n = pl.size();
  if (&rho == &rho_old) throw std::invalid_argument("density_summation_normalised: rho aliases rho_old");
  rho.resize(n);
  std::vector<double>& out = rho;
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    double s = m[i] * pl.W0;
    double shepard = m[i] / rho_old[i] * pl.W0;
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      const int j = pl.j[k];
      s += m[j] * pl.W[k];
      shepard += m[j] / rho_old[j] * pl.W[k];
    }
    out[i] = s / shepard;
  }
}

template void density_summation_normalised(const neighbors::PairListOf<Vec2>&,
                                           const std::vector<double>&, const std::vector<double>&,
                                           std::vector<double>&);
template void density_summation_normalised(const neighbors::PairListOf<Vec3>&,
                                           const std::vector<double>&, const std::vector<double>&,
                                           std::vector<double>&);

double lattice_number_density(const kernels::Kernel2& kernel, double dx) {
  return std::visit(
      [&](const auto& k) {
        const int reach = static_cast<int>(std::ceil(k.support() / dx)) + 1;
        double s = 0.0;
        for (int a = -reach; a <= reach; ++a)
          for (int b = -reach; b <= reach; ++b) s += k.W(dx * std::hypot(double(a), double(b)));
        return s;
      },
      kernel);
}

double lattice_number_density(const kernels::Kernel3& kernel, double dx) {
  return std::visit(
      [&](const auto& k) {
        const int reach = static_cast<int>(std::ceil(k.support() / dx)) + 1;
        double s = 0.0;
        for (int a = -reach; a <= reach; ++a)
          for (int b = -reach; b <= reach; ++b)
            for (int c = -reach; c <= reach; ++c)
              s += k.W(dx * std::sqrt(double(a * a + b * b + c * c)));
        return s;
      },
      kernel);
}

}  // namespace sph::physics
