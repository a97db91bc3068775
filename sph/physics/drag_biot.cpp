#include "sph/physics/drag_biot.h"

#include <cmath>
#include <stdexcept>

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

namespace {
constexpr double kTolerance = 1e-10;   // relative residual of the implicit velocities
constexpr int kMaxIterations = 2000;
}  // namespace

template <class V>
DragSolve apply_biot_drag(const neighbors::PairListOf<V>& cross, const std::vector<char>& soil,
                          const std::vector<double>& im, const std::vector<double>& volume,
                          double coefficient, double dt, std::vector<V>& v, BiotDragWork<V>& w) {
  const int n = cross.size();
  DragSolve out;
  if (n == 0 || cross.pairs() == 0) return out;
  const double hc = dt * coefficient;
  // Warm start: the last solve's change u - v (a quasi-steady seepage asks the same of every
  // half step); u = v at the first solve or after the particles changed.
  const bool warm = w.change.size() == static_cast<std::size_t>(n);
  w.u.resize(n);
  for (int i = 0; i < n; ++i) w.u[i] = warm && im[i] > 0 ? v[i] + w.change[i] : v[i];
  w.r.resize(n);
  w.z.resize(n);
  w.p.resize(n);
  w.q.resize(n);
  w.diag.resize(n);
  // A fixed particle (im = 0) keeps its velocity: an identity row, its pairs moved to the
  // right-hand side of its free neighbours. A free row: m_i + dt sum c_ij on the diagonal.
  auto fixed = [&](int i) { return !(im[i] > 0); };
  const bool parallel = n >= kParallelMinParticles;
  // r = b - A u: m_i (v_i - u_i) + dt sum_j c_ij (u_j - u_i), u_j = v_j for a fixed j.
  double bnorm2 = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : bnorm2) if (parallel)
  for (int i = 0; i < n; ++i) {
    if (fixed(i)) {
      w.diag[i] = 1.0;
      w.r[i] = V{};
      continue;
    }
    const double mi = 1.0 / im[i];
    double d = mi;
    V res = (v[i] - w.u[i]) * mi;
    for (int k = cross.offset[i]; k < cross.offset[i + 1]; ++k) {
      const int j = cross.j[k];
      const double c = hc * volume[i] * volume[j] * cross.W[k];
      d += c;
      res += (w.u[j] - w.u[i]) * c;
    }
    w.diag[i] = d;
    w.r[i] = res;
    bnorm2 += norm2(v[i] * mi) / d;
  }
  double rz = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : rz) if (parallel)
  for (int i = 0; i < n; ++i) {
    w.z[i] = w.r[i] / w.diag[i];
    w.p[i] = w.z[i];
    rz += dot(w.r[i], w.z[i]);
  }
  const double scale = std::sqrt(std::max(bnorm2, 1e-300));
  int it = 0;
  while (std::sqrt(std::max(rz, 0.0)) > kTolerance * scale) {
    if (++it > kMaxIterations)
      throw std::runtime_error("the implicit Biot drag did not converge in " +
                               std::to_string(kMaxIterations) + " iterations (relative residual " +
                               std::to_string(std::sqrt(rz) / scale) + ")");
    double pq = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : pq) if (parallel)
    for (int i = 0; i < n; ++i) {
      if (fixed(i)) {
        w.q[i] = V{};
        continue;
      }
      V y = w.p[i] * (1.0 / im[i]);
      for (int k = cross.offset[i]; k < cross.offset[i + 1]; ++k) {
        const int j = cross.j[k];
        if (fixed(j)) {
          y += w.p[i] * (hc * volume[i] * volume[j] * cross.W[k]);
          continue;
        }
        y += (w.p[i] - w.p[j]) * (hc * volume[i] * volume[j] * cross.W[k]);
      }
      w.q[i] = y;
      pq += dot(w.p[i], y);
    }
    const double alpha = rz / pq;
    double rz_new = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : rz_new) if (parallel)
    for (int i = 0; i < n; ++i) {
      w.u[i] += w.p[i] * alpha;
      w.r[i] -= w.q[i] * alpha;
      w.z[i] = w.r[i] / w.diag[i];
      rz_new += dot(w.r[i], w.z[i]);
    }
    const double beta = rz_new / rz;
    rz = rz_new;
#pragma omp parallel for schedule(static) if (parallel)
    for (int i = 0; i < n; ++i) w.p[i] = w.z[i] + w.p[i] * beta;
  }
  out.iterations = it;
  out.residual = std::sqrt(std::max(rz, 0.0)) / scale;
  w.change.resize(n);
  for (int i = 0; i < n; ++i) w.change[i] = w.u[i] - v[i];
  // The impulses of the implicit velocities, pair by pair: equal and opposite.
  for (int i = 0; i < n; ++i) {
    if (!soil[i]) continue;
    for (int k = cross.offset[i]; k < cross.offset[i + 1]; ++k) {
      const int j = cross.j[k];
      const V J = (w.u[j] - w.u[i]) * (hc * volume[i] * volume[j] * cross.W[k]);
      v[i] += J * im[i];
      v[j] -= J * im[j];
    }
  }
  return out;
}

template DragSolve apply_biot_drag(const neighbors::PairListOf<Vec2>&, const std::vector<char>&,
                                   const std::vector<double>&, const std::vector<double>&, double,
                                   double, std::vector<Vec2>&, BiotDragWork<Vec2>&);
template DragSolve apply_biot_drag(const neighbors::PairListOf<Vec3>&, const std::vector<char>&,
                                   const std::vector<double>&, const std::vector<double>&, double,
                                   double, std::vector<Vec3>&, BiotDragWork<Vec3>&);

}  // namespace sph::physics
