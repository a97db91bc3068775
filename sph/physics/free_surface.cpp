#include "sph/physics/free_surface.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

int flag_free_surface(const std::vector<double>& rho, double rho0, double beta,
                      std::vector<char>& flag) {
  const int n = static_cast<int>(rho.size());
  flag.resize(n);
  int count = 0;
  const double limit = beta * rho0;
  for (int i = 0; i < n; ++i) {
    flag[i] = rho[i] < limit;
    count += flag[i];
  }
  return count;
}

template <int D>
int flag_free_surface_divergence(const ParticleSetOf<D>& s,
                                 const neighbors::PairListOf<Vec<D>>& pl,
                                 const std::vector<double>& rho, double rho0, double limit,
                                 std::vector<char>& flag) {
  const int n = s.size();
  flag.resize(n, 0);
  int count = 0;
#pragma omp parallel for reduction(+ : count) schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    // A compressed particle keeps its pressure whatever its position divergence says.
    if (!s.is_boundary(i) && !flag[i] && rho[i] < rho0) {
      double div = 0.0;
      for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k)
        div -= dot(pl.rij[k], pl.gradW[k]) * (s.m[pl.j[k]] / rho0);
      if (div < limit) flag[i] = 1;
    }
    count += flag[i];
  }
  return count;
}

template <int D>
int flag_free_surface_alone(const ParticleSetOf<D>& s, const neighbors::PairListOf<Vec<D>>& pl,
                            double rho0, double limit, std::vector<char>& flag) {
  const int n = s.size();
  flag.resize(n, 0);
  int count = 0;
#pragma omp parallel for reduction(+ : count) schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    if (!s.is_boundary(i) && !flag[i]) {
      double div = 0.0;
      for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k)
        if (!s.is_boundary(pl.j[k])) div -= dot(pl.rij[k], pl.gradW[k]) * (s.m[pl.j[k]] / rho0);
      if (div < limit) flag[i] = 1;
    }
    count += flag[i];
  }
  return count;
}

template int flag_free_surface_alone<2>(const ParticleSetOf<2>&, const neighbors::PairListOf<Vec2>&,
                                        double, double, std::vector<char>&);
template int flag_free_surface_alone<3>(const ParticleSetOf<3>&, const neighbors::PairListOf<Vec3>&,
                                        double, double, std::vector<char>&);

template int flag_free_surface_divergence<2>(const ParticleSetOf<2>&,
                                             const neighbors::PairListOf<Vec2>&,
                                             const std::vector<double>&, double, double,
                                             std::vector<char>&);
template int flag_free_surface_divergence<3>(const ParticleSetOf<3>&,
                                             const neighbors::PairListOf<Vec3>&,
                                             const std::vector<double>&, double, double,
                                             std::vector<char>&);

}  // namespace sph::physics
