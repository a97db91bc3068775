#include "sph/physics/drag_biot.h"

#include <algorithm>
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
  Eigen::VectorXd b, x;
};

namespace {
constexpr double kTolerance = 1e-10;   // relative residual of the implicit velocities
constexpr int kMaxIterations = 2000;
// The relative modes that both interpolants smooth away (a checkerboard of seepage) are damped
// through the points' own values at this rate per step: (1 - theta)^2 lambda dt.
constexpr double kZeroModeDamping = 0.1;
// A kept factorisation is made again once a solve needs more iterations than this with it.
constexpr int kRefactor = 6;
// The factorisation pays for its triangular solves (about ten matrix products each) where the
// drag is stiff: lambda dt above this (the embankment of 6.4: 25-25000; 6.2.3: 1.4-14).
constexpr double kFactorFrom = 20.0;
}  // namespace

template <class V>
DragSolve apply_biot_drag(const neighbors::PairListOf<V>& cross,
                          const neighbors::PairListOf<V>& water_pairs,
                          const neighbors::PairListOf<V>& soil_pairs,
                          const std::vector<char>& phase, const std::vector<double>& im,
                          const std::vector<double>& vol, double coefficient, double lambda_dt,
                          double dt, std::vector<V>& v, BiotDragWork<V>& w) {
  const int n = cross.size();
  DragSolve out;
  if (n == 0 || cross.pairs() == 0) return out;
  const bool parallel = n >= kParallelMinParticles;
  const double W0 = soil_pairs.W0;
  // The own value's share: (1 - theta)^2 lambda dt = kZeroModeDamping, theta in [0, 1].
  const double own = std::sqrt(std::min(1.0, kZeroModeDamping / std::max(lambda_dt, 1e-300)));
  const double theta = 1.0 - own;
  auto own_list = [&](int i) -> const neighbors::PairListOf<V>& {
    return phase[i] == 2 ? soil_pairs : water_pairs;
  };
  auto active = [&](int i) { return phase[i] == 1 || phase[i] == 2; };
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
  // K u. First the relative velocity at every point p of either phase,
  //   delta_p = theta v~own(p) + (1 - theta) u_p - v~other(p),
  // then each particle's share of the points around it (gathers, no atomics).
  auto apply_K = [&](const std::vector<V>& u, std::vector<V>& Ku) {
#pragma omp parallel for schedule(static) if (parallel)
    for (int p = 0; p < n; ++p) {
      if (!active(p) || w.phi[p] <= 0) {
        w.delta[p] = V{};
        continue;
      }
      const neighbors::PairListOf<V>& ol = own_list(p);
      V ao = u[p] * (vol[p] * W0), ax;
      for (int k = ol.offset[p]; k < ol.offset[p + 1]; ++k)
        if (phase[ol.j[k]] == phase[p]) ao += u[ol.j[k]] * (vol[ol.j[k]] * ol.W[k]);
      for (int k = cross.offset[p]; k < cross.offset[p + 1]; ++k)
        ax += u[cross.j[k]] * (vol[cross.j[k]] * cross.W[k]);
      w.delta[p] = ao * (theta / w.s_own[p]) + u[p] * own - ax / w.s_other[p];
    }
#pragma omp parallel for schedule(static) if (parallel)
    for (int i = 0; i < n; ++i) {
      if (!active(i)) {
        Ku[i] = V{};
        continue;
      }
      // d delta_p / d u_i: theta V_i W_pi / S_own(p) (+ 1 - theta at p = i) at the points of
      // i's phase, -V_i W_pi / S_other(p) at the other phase's.
      const neighbors::PairListOf<V>& ol = own_list(i);
      V g = w.delta[i] * (vol[i] * w.phi[i] * (theta * vol[i] * W0 / w.s_own[i] + own));
      for (int k = ol.offset[i]; k < ol.offset[i + 1]; ++k) {
        const int p = ol.j[k];
        if (phase[p] != phase[i] || w.phi[p] <= 0) continue;
        g += w.delta[p] * (vol[p] * w.phi[p] * theta * vol[i] * ol.W[k] / w.s_own[p]);
      }
      for (int k = cross.offset[i]; k < cross.offset[i + 1]; ++k) {
        const int p = cross.j[k];
        if (w.phi[p] <= 0) continue;
        g -= w.delta[p] * (vol[p] * w.phi[p] * vol[i] * cross.W[k] / w.s_other[p]);
      }
      Ku[i] = g * coefficient;
    }
  };
  w.delta.resize(n);
  w.Ku.resize(n);
  w.r.resize(n);
  w.z.resize(n);
  w.p.resize(n);
  w.q.resize(n);
  w.diag.resize(n);
  // The Jacobi preconditioner: m_i + dt C sum_p V_p phi_p (d delta_p / d u_i)^2.
  const double hc = dt * coefficient;
#pragma omp parallel for schedule(static) if (parallel)
  for (int i = 0; i < n; ++i) {
    double d = 0.0;
    if (active(i)) {
      const neighbors::PairListOf<V>& ol = own_list(i);
      const double self = theta * vol[i] * W0 / w.s_own[i] + own;
      d = vol[i] * w.phi[i] * self * self;
      for (int k = ol.offset[i]; k < ol.offset[i + 1]; ++k) {
        const int p = ol.j[k];
        if (phase[p] != phase[i] || w.phi[p] <= 0) continue;
        const double b = theta * vol[i] * ol.W[k] / w.s_own[p];
        d += vol[p] * w.phi[p] * b * b;
      }
      for (int k = cross.offset[i]; k < cross.offset[i + 1]; ++k) {
        const int p = cross.j[k];
        if (w.phi[p] <= 0) continue;
        const double a = vol[i] * cross.W[k] / w.s_other[p];
        d += vol[p] * w.phi[p] * a * a;
      }
    }
    w.diag[i] = 1.0 / im[i] + hc * d;
  }
  // 2D: the factorised preconditioner, assembled point by point from delta_p's stencil.
  auto factorise = [&]() {
    if (!w.factor) w.factor = std::make_shared<DragFactor>();
    DragFactor& f = *w.factor;
    f.triplets.clear();
    std::vector<std::pair<int, double>> st;
    for (int i = 0; i < n; ++i) f.triplets.emplace_back(i, i, 1.0 / im[i]);
    for (int p = 0; p < n; ++p) {
      if (!active(p) || w.phi[p] <= 0) continue;
      st.clear();
      const neighbors::PairListOf<V>& ol = own_list(p);
      st.emplace_back(p, theta * vol[p] * W0 / w.s_own[p] + own);
      for (int k = ol.offset[p]; k < ol.offset[p + 1]; ++k)
        if (phase[ol.j[k]] == phase[p]) st.emplace_back(ol.j[k], theta * vol[ol.j[k]] * ol.W[k] / w.s_own[p]);
      for (int k = cross.offset[p]; k < cross.offset[p + 1]; ++k)
        st.emplace_back(cross.j[k], -vol[cross.j[k]] * cross.W[k] / w.s_other[p]);
      const double c = hc * vol[p] * w.phi[p];
      for (const auto& a : st)
        for (const auto& b : st)
          if (a.first >= b.first) f.triplets.emplace_back(a.first, b.first, c * a.second * b.second);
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
    if (lambda_dt > kFactorFrom) factored = w.factor_n == n ? true : factorise();
  }
  // z = P^-1 r: the kept factorisation per component, or the diagonal.
  auto precondition = [&]() {
    if (factored) {
      DragFactor& f = *w.factor;
      f.b.resize(n);
      for (int c = 0; c < V::kDim; ++c) {
        for (int i = 0; i < n; ++i) f.b[i] = w.r[i][c];
        f.x = f.ldlt.solve(f.b);
        for (int i = 0; i < n; ++i) w.z[i][c] = f.x[i];
      }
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
  double bnorm2 = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : bnorm2) if (parallel)
  for (int i = 0; i < n; ++i) {
    const double mi = 1.0 / im[i];
    w.r[i] = (v[i] - w.u[i]) * mi - w.Ku[i] * dt;
    bnorm2 += norm2(v[i] * mi) / w.diag[i];
  }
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
  const double scale = std::sqrt(std::max(bnorm2, 1e-300));
  int it = 0;
  double res = residual_norm();
  while (res > kTolerance * scale) {
    if (++it > kMaxIterations)
      throw std::runtime_error("the implicit Biot drag did not converge in " +
                               std::to_string(kMaxIterations) + " iterations (relative residual " +
                               std::to_string(res / scale) + ")");
    apply_K(w.p, w.q);
    double pq = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : pq) if (parallel)
    for (int i = 0; i < n; ++i) {
      w.q[i] = w.p[i] * (1.0 / im[i]) + w.q[i] * dt;
      pq += dot(w.p[i], w.q[i]);
    }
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
  out.residual = res / scale;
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
                                   double, double, std::vector<Vec2>&, BiotDragWork<Vec2>&);
template DragSolve apply_biot_drag(const neighbors::PairListOf<Vec3>&,
                                   const neighbors::PairListOf<Vec3>&,
                                   const neighbors::PairListOf<Vec3>&, const std::vector<char>&,
                                   const std::vector<double>&, const std::vector<double>&, double,
                                   double, double, std::vector<Vec3>&, BiotDragWork<Vec3>&);

}  // namespace sph::physics
