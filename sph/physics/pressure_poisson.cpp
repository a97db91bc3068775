#include "sph/physics/pressure_poisson.h"


#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

template <int D>
PoissonStats PressurePoisson::solve(const PoissonInputOf<D>& in, double tolerance, int max_iterations,
                                    std::vector<double>& p) {
  const ParticleSetOf<D>& s = in.particles;
  const neighbors::PairListOf<Vec<D>>& pl = in.pairs;
  const std::vector<double>& rho = in.rho;
  const int n = s.size();
  const double eta2 = 0.01 * in.h * in.h;
  const double dt2 = in.dt * in.dt;
  PoissonStats st;

  // Wet walls: wall particles whose Laplacian couples them to the material strongly enough
  // (at least 10 % of their row). A wall cluster tied to the material only through the edge
  // of the kernel would make the Neumann rows nearly singular.
  wet_.assign(n, 0);
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    if (!s.is_boundary(i)) continue;
    double material = 0.0, all = 0.0;
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      const double F = -dot(pl.rij[k], pl.gradW[k]) / (pl.r[k] * pl.r[k] + eta2);
      all += F;
      if (!s.is_boundary(pl.j[k])) material += F;
    }
    wet_[i] = material > 0.1 * all;
  }
  row_.assign(n, -1);
  int nu = 0;
  for (int i = 0; i < n; ++i) {
    const bool node = s.is_boundary(i) ? wet_[i] != 0 : !in.free_surface[i];
    if (node) row_[i] = nu++;
    else p[i] = s.is_boundary(i) ? 0.0 : in.surface_pressure;
  }
  st.unknowns = nu;
  if (nu == 0) return st;

  // The matrix is assembled directly in compressed rows, into storage kept between steps. It
  // is symmetric (A_ij is computed from the same pair values on either side); pair rows are
  // sorted by index and the unknown numbering is monotone, so each row comes out sorted, with
  // the diagonal placed between the neighbours before and after i.
  unknown_row_starts(pl, row_, nu, outer_);
  int* outer = outer_.data();
  inner_.resize(outer[nu]);
  value_.resize(outer[nu]);
  b_.resize(nu);
  x_.resize(nu);
  int* inner = inner_.data();
  double* value = value_.data();
  double* b = b_.data();
  double* x = x_.data();
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    const int ri = row_[i];
    if (ri < 0) continue;
    const double Vi = s.m[i] / rho[i];
    const bool wall = s.is_boundary(i);
    double diag = 0.0, rhs = 0.0, known = 0.0;
    int t = outer[ri];
    int tdiag = -1;
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      const int j = pl.j[k];
      const double F = dot(pl.rij[k], pl.gradW[k]) / (pl.r[k] * pl.r[k] + eta2);
      const double A = -Vi * (s.m[j] / rho[j]) * 4.0 / (rho[i] + rho[j]) * F;  // >= 0
      if (wall && s.is_boundary(j) && !wet_[j]) continue;  // dry wall: not a neighbour
      diag += A;
      const int rj = row_[j];
      if (rj >= 0) {
        if (tdiag < 0 && rj > ri) tdiag = t++;
        inner[t] = rj;
        value[t] = -A;
        ++t;
      } else if (!s.is_boundary(j)) {
        known += A * p[j];   // a free-surface neighbour's Dirichlet value
      }
      if (wall) rhs += A * in.rho0 * dot(in.g, pl.rij[k]);
    }
    if (tdiag < 0) tdiag = t++;
    if (!(diag > 0)) {
      diag = 1.0;
      rhs = 0.0;
    } else if (!wall) {
      double source = in.alpha * (in.rho0 - rho[i]) / (in.rho0 * dt2);
      if (!in.divergence.empty()) source += in.divergence[i] / in.dt;
      rhs = -Vi * source;
    }
    inner[tdiag] = ri;
    value[tdiag] = diag;
    b[ri] = in.surface_pressure != 0 ? rhs + known : rhs;
    x[ri] = p[i];
  }

  const SymmetricRows K{nu, outer, inner, value};
  if (amg_) {
    // Embedded in one slot per particle, so that a hierarchy can serve the next steps while
    // the free surface and the wet walls change.
    slot_.resize(nu);
    for (int i = 0; i < n; ++i)
      if (row_[i] >= 0) slot_[row_[i]] = i;
    const AmgStats a = amg_solver_.solve_embedded(K, slot_.data(), n, b, x, tolerance, max_iterations);
    st.iterations = a.iterations;
    st.residual = a.residual;
    st.converged = a.converged;
  } else {
    // ICCG; an IC(0) that breaks down leaves the diagonal preconditioner.
    solver_.factorize(K);
    const CgStats c = solver_.solve(K, b, x, tolerance, max_iterations);
    st.iterations = c.iterations;
    st.residual = c.residual;
    st.converged = c.converged;
  }
  for (int i = 0; i < n; ++i)
    if (row_[i] >= 0) p[i] = x[row_[i]];
  extend_to_dry_walls(in, p);
  return st;
}

template <int D>
void PressurePoisson::extend_to_dry_walls(const PoissonInputOf<D>& in, std::vector<double>& p) const {
  const ParticleSetOf<D>& s = in.particles;
  const neighbors::PairListOf<Vec<D>>& pl = in.pairs;
  const int n = s.size();
  // A dry wall particle in the kernel reach of the material (the second row of a wall, weakly
  // tied to the material) takes the kernel average of its material and wet-wall neighbours'
  // pressures, each carried hydrostatically to it (Adami et al. 2012): left at p = 0, it
  // would halve the pressure force of the pairs that reach it (a tank's side wall carried
  // 4-11 % less than rho g H^2 / 2, more so at finer spacings).
  // Each dry particle reads only material and wet-wall pressures, so they are set in place.
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    if (!s.is_boundary(i) || wet_[i]) continue;
    double sw = 0.0, sp = 0.0;
    bool material = false;
    for (int k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
      const int j = pl.j[k];
      const bool wall = s.is_boundary(j);
      if (wall && !wet_[j]) continue;
      material = material || !wall;
      sw += pl.W[k];
      sp += pl.W[k] * (p[j] + in.rho0 * dot(in.g, pl.rij[k]));
    }
    p[i] = material && sw > 0 ? std::max(0.0, sp / sw) : 0.0;
  }
}

template PoissonStats PressurePoisson::solve<2>(const PoissonInputOf<2>&, double, int,
                                               std::vector<double>&);
template PoissonStats PressurePoisson::solve<3>(const PoissonInputOf<3>&, double, int,
                                               std::vector<double>&);

}  // namespace sph::physics
