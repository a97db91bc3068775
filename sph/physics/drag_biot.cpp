#include "sph/physics/drag_biot.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

struct DragFactor {
  Eigen::SparseMatrix<double> A;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  std::vector<Eigen::Triplet<double>> triplets;
};

namespace {
// The relative residual of the implicit velocities. 1e-8 gives the ch. 6 runs of 1e-10 to
// every printed digit (6.2.3's fronts and runout, the embankment's front, Darcy, Terzaghi, the
// layer at rest, the drag block; 2026-12-24) in half the iterations (6.2.3: 8.4 -> 4.2 a step).
// Looser is not safe: the residual is judged against M v, and where the seepage is a small
// part of the velocity (the embankment: 1e-6 of it) it is the seepage that a looser solve loses.
constexpr double kTolerance = 1e-8;
constexpr int kMaxIterations = 2000;
// The relative modes that both interpolants smooth away (a checkerboard of seepage) are damped
// through the points' own values at this rate per solve: (1 - theta)^2 lambda dt, dt the
// solve's interval. The scheme solves once a step; until 2026-12-24 it solved twice, over half
// steps at 0.1 each, and 0.2 over the whole step keeps that damping (and the results: the
// embankment's runout to 0.02 %; at 0.1 it ran 1.7 % further, the smoothing left halved).
constexpr double kZeroModeDamping = 0.2;
// A kept factorisation is made again once a solve needs more iterations than this with it.
constexpr int kRefactor = 6;
// The factorisation pays for its triangular solves (about ten matrix products each) where the
// drag is stiff: lambda dt above this (the embankment of 6.4: 50-50000; 6.2.3: 2.8 at the
// book's DT, 14 at 1.5e-4 s).
constexpr double kFactorFrom = 20.0;
}  // namespace

// z = A^-1 r with A = P^T L D L^T P, the kept factorisation, for all the components at once:
// one pass over L for each sweep (Eigen's solve runs them one component after the other).
// Eigen's LDL^T keeps the strictly lower part of the unit L (its rows below each column).
template <class V>
void solve_factored(const DragFactor& f, const std::vector<V>& r, std::vector<V>& z,
                    std::vector<V>& y) {
  const int n = static_cast<int>(r.size());
  const Eigen::SparseMatrix<double>& L = f.ldlt.matrixL().nestedExpression();
  assert(L.isCompressed());
  const int* P = f.ldlt.permutationP().indices().data();
  const int* Pinv = f.ldlt.permutationPinv().indices().data();
  const auto& D = f.ldlt.vectorD();
  const int* start = L.outerIndexPtr();
  const int* row = L.innerIndexPtr();
  const double* val = L.valuePtr();
  y.resize(n);
  for (int i = 0; i < n; ++i) y[P[i]] = r[i];
  for (int j = 0; j < n; ++j) {   // L (unit lower, by columns)
    const V yj = y[j];
    for (int k = start[j]; k < start[j + 1]; ++k) y[row[k]] -= yj * val[k];
  }
  for (int j = 0; j < n; ++j) y[j] = y[j] / D[j];
  for (int j = n - 1; j >= 0; --j) {   // L^T (unit upper: column j of L is row j of L^T)
    V yj = y[j];
    for (int k = start[j]; k < start[j + 1]; ++k) yj -= y[row[k]] * val[k];
    y[j] = yj;
  }
  z.resize(n);
  for (int i = 0; i < n; ++i) z[Pinv[i]] = y[i];
}

template <class V>
DragSolve apply_biot_drag(const neighbors::PairListOf<V>& cross,
                          const neighbors::PairListOf<V>& water_pairs,
                          const neighbors::PairListOf<V>& soil_pairs,
                          const std::vector<char>& phase, const std::vector<double>& im,
                          const std::vector<double>& vol, double coefficient, double lambda_dt,
                          double dt, std::vector<V>& v, BiotDragWork<V>& w,
                          const std::vector<double>* scale) {
  const int n = cross.size();
  DragSolve out;
  if (n == 0 || cross.pairs() == 0) return out;
  const bool parallel = run_parallel_light(n);
  const double W0 = soil_pairs.W0;
  auto factor = [&](int p) { return scale ? (*scale)[p] : 1.0; };
  const std::vector<double>& own = w.own;
  auto own_list = [&](int i) -> const neighbors::PairListOf<V>& {
    return phase[i] == 2 ? soil_pairs : water_pairs;
  };
  auto active = [&](int i) { return phase[i] == 1 || phase[i] == 2; };
  const double hc = dt * coefficient;
  // The stencils belong to the configuration: the second solve of a step and the first of the
  // next see the same particles, and the caller says so (stencils_valid).
  const bool reuse = w.stencils_valid && w.stencils_dt == dt &&
                     w.b_count.size() == static_cast<std::size_t>(n);
  if (!reuse) {
    // The own value's share at each point: (1 - theta)^2 lambda dt = kZeroModeDamping, theta in
    // [0, 1], lambda dt scaled by the point's factor (soil layers: (n_p / n)^2 k / k_p).
    w.own.resize(n);
    w.largest_lambda_dt = 0.0;
    for (int p = 0; p < n; ++p) {
      const double ldt = lambda_dt * factor(p);
      w.own[p] = std::sqrt(std::min(1.0, kZeroModeDamping / std::max(ldt, 1e-300)));
      w.largest_lambda_dt = std::max(w.largest_lambda_dt, ldt);
    }
    // The supports of the two interpolants at each point, and its share phi of the other phase.
    w.s_own.assign(n, 0.0);
    w.s_other.assign(n, 0.0);
    w.phi.assign(n, 0.0);
#pragma omp parallel for schedule(static) if (parallel)
    for (int p = 0; p < n; ++p) {
      if (!active(p)) continue;
      const neighbors::PairListOf<V>& ol = own_list(p);
      double so = vol[p] * W0, sx = 0.0;
      for (int k = ol.offset[p]; k < ol.offset[p + 1]; ++k)
        if (phase[ol.j[k]] == phase[p]) so += vol[ol.j[k]] * ol.W[k];
      for (int k = cross.offset[p]; k < cross.offset[p + 1]; ++k) sx += vol[cross.j[k]] * cross.W[k];
      w.s_own[p] = so;
      w.s_other[p] = sx;
      w.phi[p] = sx > 0 ? 0.5 * std::min(1.0, sx / so) : 0.0;   // half: both phases' points
    }
    // The stencils of K, made once per solve. Row p of B: delta_p = sum_k B_pk u_k,
    //   delta_p = theta v~own(p) + (1 - theta) u_p - v~other(p);
    // row i of B^T carries each point's weight: (B^T)_ip = V_p phi_p B_pi, so that
    // K u = C B^T (B u) is two passes over stored coefficients (gathers, no atomics). Both rows
    // of a particle have room for itself, its own phase's neighbours and the other phase's.
    w.row_start.resize(n + 1);
    w.row_start[0] = 0;
    for (int i = 0; i < n; ++i) {
      const neighbors::PairListOf<V>& ol = own_list(i);
      const int room = active(i) ? 1 + (ol.offset[i + 1] - ol.offset[i]) +
                                       (cross.offset[i + 1] - cross.offset[i])
                                 : 0;
      w.row_start[i + 1] = w.row_start[i] + room;
    }
    const std::size_t room = static_cast<std::size_t>(w.row_start[n]);
    w.b_col.resize(room);
    w.b_val.resize(room);
    w.bt_col.resize(room);
    w.bt_val.resize(room);
    w.b_count.resize(n);
    w.bt_count.resize(n);
    w.diag.resize(n);
#pragma omp parallel for schedule(static) if (parallel)
    for (int p = 0; p < n; ++p) {
      int c = 0;
      if (active(p) && w.phi[p] > 0) {
        int* col = w.b_col.data() + w.row_start[p];
        double* val = w.b_val.data() + w.row_start[p];
        const neighbors::PairListOf<V>& ol = own_list(p);
        const double so = (1.0 - own[p]) / w.s_own[p], sx = 1.0 / w.s_other[p];
        col[c] = p, val[c++] = vol[p] * W0 * so + own[p];
        for (int k = ol.offset[p]; k < ol.offset[p + 1]; ++k) {
          const int j = ol.j[k];
          if (phase[j] == phase[p]) col[c] = j, val[c++] = vol[j] * ol.W[k] * so;
        }
        for (int k = cross.offset[p]; k < cross.offset[p + 1]; ++k)
          col[c] = cross.j[k], val[c++] = -vol[cross.j[k]] * cross.W[k] * sx;
      }
      w.b_count[p] = c;
    }
    // B^T, and the Jacobi preconditioner m_i + dt C sum_p V_p phi_p B_pi^2 from it.
#pragma omp parallel for schedule(static) if (parallel)
    for (int i = 0; i < n; ++i) {
      int c = 0;
      double d = 0.0;
      if (active(i)) {
        int* col = w.bt_col.data() + w.row_start[i];
        double* val = w.bt_val.data() + w.row_start[i];
        const neighbors::PairListOf<V>& ol = own_list(i);
        auto add = [&](int p, double b) {
          const double bt = vol[p] * w.phi[p] * factor(p) * b;
          col[c] = p, val[c++] = bt;
          d += bt * b;
        };
        if (w.phi[i] > 0) add(i, (1.0 - own[i]) * vol[i] * W0 / w.s_own[i] + own[i]);
        for (int k = ol.offset[i]; k < ol.offset[i + 1]; ++k) {
          const int p = ol.j[k];
          if (phase[p] == phase[i] && w.phi[p] > 0)
            add(p, (1.0 - own[p]) * vol[i] * ol.W[k] / w.s_own[p]);
        }
        for (int k = cross.offset[i]; k < cross.offset[i + 1]; ++k) {
          const int p = cross.j[k];
          if (w.phi[p] > 0) add(p, -vol[i] * cross.W[k] / w.s_other[p]);
        }
      }
      w.bt_count[i] = c;
      w.diag[i] = 1.0 / im[i] + hc * d;
    }
    w.stencils_valid = true;
    w.stencils_dt = dt;
  }
  const double largest = w.largest_lambda_dt;
  auto apply_K = [&](const std::vector<V>& u, std::vector<V>& Ku) {
#pragma omp parallel for schedule(static) if (parallel)
    for (int p = 0; p < n; ++p) {
      const int* col = w.b_col.data() + w.row_start[p];
      const double* val = w.b_val.data() + w.row_start[p];
      V d{};
      for (int k = 0; k < w.b_count[p]; ++k) d += u[col[k]] * val[k];
      w.delta[p] = d;
    }
#pragma omp parallel for schedule(static) if (parallel)
    for (int i = 0; i < n; ++i) {
      const int* col = w.bt_col.data() + w.row_start[i];
      const double* val = w.bt_val.data() + w.row_start[i];
      V g{};
      for (int k = 0; k < w.bt_count[i]; ++k) g += w.delta[col[k]] * val[k];
      Ku[i] = g * coefficient;
    }
  };
  w.delta.resize(n);
  w.Ku.resize(n);
  w.r.resize(n);
  w.z.resize(n);
  w.p.resize(n);
  w.q.resize(n);
  // 2D: the factorised preconditioner, assembled point by point from delta_p's stencil.
  auto factorise = [&]() {
    if (!w.factor) w.factor = std::make_shared<DragFactor>();
    DragFactor& f = *w.factor;
    f.triplets.clear();
    for (int i = 0; i < n; ++i) f.triplets.emplace_back(i, i, 1.0 / im[i]);
    for (int p = 0; p < n; ++p) {
      const int* col = w.b_col.data() + w.row_start[p];
      const double* val = w.b_val.data() + w.row_start[p];
      const double c = hc * vol[p] * w.phi[p] * factor(p);
      for (int a = 0; a < w.b_count[p]; ++a)
        for (int b = 0; b < w.b_count[p]; ++b)
          if (col[a] >= col[b]) f.triplets.emplace_back(col[a], col[b], c * val[a] * val[b]);
    }
    f.A.resize(n, n);
    f.A.setFromTriplets(f.triplets.begin(), f.triplets.end());
    f.ldlt.compute(f.A.template selfadjointView<Eigen::Lower>());
    w.factor_n = n;
    ++w.factorisations;
    return f.ldlt.info() == Eigen::Success;
  };
  bool factored = false;
  if constexpr (V::kDim == 2) {
    if (largest > kFactorFrom) factored = w.factor_n == n ? true : factorise();
  }
  // z = P^-1 r: the kept factorisation per component, or the diagonal.
  auto precondition = [&]() {
    if (factored) {
      solve_factored(*w.factor, w.r, w.z, w.y);
    } else {
      for (int i = 0; i < n; ++i) w.z[i] = w.r[i] / w.diag[i];
    }
  };
  // Warm start: the last solve's change u - v (a quasi-steady seepage asks the same of every
  // half step); u = v at the first solve or after the particles changed.
  const bool warm = w.change.size() == static_cast<std::size_t>(n);
  w.u.resize(n);
  for (int i = 0; i < n; ++i) w.u[i] = warm ? v[i] + w.change[i] : v[i];
  // r = M v - (M + dt K) u.
  apply_K(w.u, w.Ku);
  // The sums run serially, in order, so that the solve gives the same bits on any number
  // of threads.
#pragma omp parallel for schedule(static) if (parallel)
  for (int i = 0; i < n; ++i) w.r[i] = (v[i] - w.u[i]) * (1.0 / im[i]) - w.Ku[i] * dt;
  double bnorm2 = 0.0;
  for (int i = 0; i < n; ++i) bnorm2 += norm2(v[i] * (1.0 / im[i])) / w.diag[i];
  // The residual is judged in the diagonal's norm, whichever preconditioner runs.
  auto residual_norm = [&]() {
    double s2 = 0.0;
    for (int i = 0; i < n; ++i) s2 += norm2(w.r[i]) / w.diag[i];
    return std::sqrt(s2);
  };
  precondition();
  double rz = 0.0;
  for (int i = 0; i < n; ++i) {
    w.p[i] = w.z[i];
    rz += dot(w.r[i], w.z[i]);
  }
  const double b_norm = std::sqrt(std::max(bnorm2, 1e-300));
  int it = 0;
  double res = residual_norm();
  while (res > kTolerance * b_norm) {
    if (++it > kMaxIterations)
      throw std::runtime_error("the implicit Biot drag did not converge in " +
                               std::to_string(kMaxIterations) + " iterations (relative residual " +
                               std::to_string(res / b_norm) + ")");
    apply_K(w.p, w.q);
#pragma omp parallel for schedule(static) if (parallel)
    for (int i = 0; i < n; ++i) w.q[i] = w.p[i] * (1.0 / im[i]) + w.q[i] * dt;
    double pq = 0.0;
    for (int i = 0; i < n; ++i) pq += dot(w.p[i], w.q[i]);
    const double alpha = rz / pq;
#pragma omp parallel for schedule(static) if (parallel)
    for (int i = 0; i < n; ++i) {
      w.u[i] += w.p[i] * alpha;
      w.r[i] -= w.q[i] * alpha;
    }
    precondition();
    double rz_new = 0.0;
    for (int i = 0; i < n; ++i) rz_new += dot(w.r[i], w.z[i]);
    res = residual_norm();
    const double beta = rz_new / rz;
    rz = rz_new;
#pragma omp parallel for schedule(static) if (parallel)
    for (int i = 0; i < n; ++i) w.p[i] = w.z[i] + w.p[i] * beta;
  }
  out.iterations = it;
  out.residual = res / b_norm;
  // The kept factorisation has aged: make it again for the next solve.
  if (factored && it > kRefactor) factorise();
  // The impulses of the implicit velocities: -dt K u, summing to zero.
  apply_K(w.u, w.Ku);
  w.change.resize(n);
  for (int i = 0; i < n; ++i) {
    const V before = v[i];
    v[i] -= w.Ku[i] * (dt * im[i]);
    w.change[i] = w.u[i] - before;
  }
  return out;
}

template DragSolve apply_biot_drag(const neighbors::PairListOf<Vec2>&,
                                   const neighbors::PairListOf<Vec2>&,
                                   const neighbors::PairListOf<Vec2>&, const std::vector<char>&,
                                   const std::vector<double>&, const std::vector<double>&, double,
                                   double, double, std::vector<Vec2>&, BiotDragWork<Vec2>&,
                                   const std::vector<double>*);
template DragSolve apply_biot_drag(const neighbors::PairListOf<Vec3>&,
                                   const neighbors::PairListOf<Vec3>&,
                                   const neighbors::PairListOf<Vec3>&, const std::vector<char>&,
                                   const std::vector<double>&, const std::vector<double>&, double,
                                   double, double, std::vector<Vec3>&, BiotDragWork<Vec3>&,
                                   const std::vector<double>*);

}  // namespace sph::physics
