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
                                 double alone, std::vector<char>& flag) {
  const int n = s.size();
  flag.resize(n, 0);
  int count = 0;
#pragma omp parallel for reduction(+ : count) schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    // A compressed particle keeps its pressure whatever its position divergence says, unless
    // its material neighbours alone leave it nearly without support.
    const bool all = limit > 0 && rho[i] < rho0, own = alone > 0;
    if (!s.is_boundary(i) && !flag[i] && (all || own)) {
      double div = 0.0, div_material = 0.0;
      for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
        const double d = dot(pl.rij[k], pl.gradW[k]) * (s.m[pl.j[k]] / rho0);
        div -= d;
        if (!s.is_boundary(pl.j[k])) div_material -= d;
      }
      if ((all && div < limit) || (own && div_material < alone)) flag[i] = 1;
    }
    count += flag[i];
  }
  return count;
}

template int flag_free_surface_divergence<2>(const ParticleSetOf<2>&,
                                             const neighbors::PairListOf<Vec2>&,
                                             const std::vector<double>&, double, double,
                                             double, std::vector<char>&);
template int flag_free_surface_divergence<3>(const ParticleSetOf<3>&,
                                             const neighbors::PairListOf<Vec3>&,
                                             const std::vector<double>&, double, double,
                                             double, std::vector<char>&);

}  // namespace sph::physics
