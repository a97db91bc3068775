#include "sph/physics/conjugate_gradient_ic0.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

namespace {

// y = A p for C vectors stored interleaved (p[i C + c]); column i of the symmetric A is its
// row i, so each y_i is one column's dot product (rows split between threads, each summed in
// order: the result does not depend on the thread count, nor on C).
template <int C>
void multiply(const SymmetricRows& A, const double* p, double* y) {
  const int n = A.n;
  const int* outer = A.outer;
  const int* inner = A.inner;
  const double* value = A.value;
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    double s[C] = {};
    for (int k = outer[i]; k < outer[i + 1]; ++k) {
      const double v = value[k];
      const double* pj = p + static_cast<std::size_t>(inner[k]) * C;
      for (int c = 0; c < C; ++c) s[c] += v * pj[c];
    }
    for (int c = 0; c < C; ++c) y[static_cast<std::size_t>(i) * C + c] = s[c];
  }
}

// Component c of the dot product of two interleaved blocks.
template <int C>
double dot(const double* a, const double* b, int n, int c) {
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += a[static_cast<std::size_t>(i) * C + c] * b[static_cast<std::size_t>(i) * C + c];
  return s;
}

}  // namespace

bool ConjugateGradientIC0::factorize(const SymmetricRows& A) {
  const int n = A.n;
  const int* outer = A.outer;
  const int* inner = A.inner;
  const double* value = A.value;
  lstart_.resize(n + 1);
  inv_diag_.resize(n);
  lstart_[0] = 0;
  for (int i = 0; i < n; ++i) {
    int c = 0;
    for (int k = outer[i]; k < outer[i + 1] && inner[k] < i; ++k) ++c;
    lstart_[i + 1] = lstart_[i] + c;
  }
  lcol_.resize(lstart_[n]);
  lval_.resize(lstart_[n]);
  // Zero between rows and calls; grown, never shrunk (assign would reallocate whenever the
  // number of unknowns creeps up).
  if (work_.size() < static_cast<std::size_t>(n)) work_.resize(n, 0.0);
  factorised_ = true;
  for (int i = 0; i < n && factorised_; ++i) {
    // Row i of L: L_ik = (A_ik - sum_{m < k} L_im L_km) / L_kk over the pattern of A, k
    // ascending (so that every L_im it reads is done), then L_ii from the row's squares.
    double aii = 0.0;
    int t = lstart_[i];
    for (int k = outer[i]; k < outer[i + 1]; ++k) {
      const int c = inner[k];
      if (c < i) {
        lcol_[t] = c;
        lval_[t] = value[k];
        ++t;
      } else if (c == i) {
        aii = value[k];
      }
    }
    // Row i is scattered into a dense work row: its entries off the pattern stay zero, so
    // the sum over row k's columns needs no test of which ones row i shares (row k's
    // columns are all below k, whose values in the work row are final by then).
    double* w = work_.data();
    for (int a = lstart_[i]; a < lstart_[i + 1]; ++a) w[lcol_[a]] = lval_[a];
    double sq = 0.0;
    for (int a = lstart_[i]; a < lstart_[i + 1]; ++a) {
      const int k = lcol_[a];
      double s = w[k];
      for (int v = lstart_[k]; v < lstart_[k + 1]; ++v) s -= w[lcol_[v]] * lval_[v];
      s *= inv_diag_[k];
      w[k] = s;
      sq += s * s;
    }
    for (int a = lstart_[i]; a < lstart_[i + 1]; ++a) {
      lval_[a] = w[lcol_[a]];
      w[lcol_[a]] = 0.0;
    }
    const double pivot = aii - sq;
    if (!(pivot > 0.0) || !std::isfinite(pivot)) factorised_ = false;
    else inv_diag_[i] = 1.0 / std::sqrt(pivot);
  }
  if (!factorised_) {
    // Diagonal preconditioner: z = r / diag(A).
    for (int i = 0; i < n; ++i) {
      double d = 0.0;
      for (int k = outer[i]; k < outer[i + 1]; ++k)
        if (inner[k] == i) d = value[k];
      inv_diag_[i] = d > 0.0 ? 1.0 / d : 1.0;
    }
  }
  return factorised_;
}

template <int C>
void ConjugateGradientIC0::precondition(const double* r, double* z) const {
  const int n = static_cast<int>(inv_diag_.size());
  const double* d = inv_diag_.data();
  if (!factorised_) {
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < C; ++c) z[i * C + c] = r[i * C + c] * d[i];
    return;
  }
  const int* ls = lstart_.data();
  const int* lc = lcol_.data();
  const double* lv = lval_.data();
  // L y = r, by rows.
  for (int i = 0; i < n; ++i) {
    double s[C];
    for (int c = 0; c < C; ++c) s[c] = r[i * C + c];
    for (int a = ls[i]; a < ls[i + 1]; ++a) {
      const double l = lv[a];
      const double* zk = z + static_cast<std::size_t>(lc[a]) * C;
      for (int c = 0; c < C; ++c) s[c] -= l * zk[c];
    }
    for (int c = 0; c < C; ++c) z[i * C + c] = s[c] * d[i];
  }
  // L^T z = y, by the columns of L^T (the rows of L), in place.
  for (int i = n - 1; i >= 0; --i) {
    double zi[C];
    for (int c = 0; c < C; ++c) {
      zi[c] = z[i * C + c] * d[i];
      z[i * C + c] = zi[c];
    }
    for (int a = ls[i]; a < ls[i + 1]; ++a) {
      const double l = lv[a];
      double* zk = z + static_cast<std::size_t>(lc[a]) * C;
      for (int c = 0; c < C; ++c) zk[c] -= l * zi[c];
    }
  }
}

template <int C>
CgStats ConjugateGradientIC0::run(const SymmetricRows& A, const double* const* b,
                                  double* const* x, double tolerance, int max_iterations) {
  const int n = A.n;
  const std::size_t size = static_cast<std::size_t>(n) * C;
  r_.resize(size);
  z_.resize(size);
  p_.resize(size);
  q_.resize(size);
  double* r = r_.data();
  double* z = z_.data();
  double* p = p_.data();
  double* q = q_.data();
  double bb[C], threshold[C], rr[C], rz[C];
  bool active[C];
  int iterations[C];
  CgStats st;
  st.converged = true;
  for (int c = 0; c < C; ++c)
    for (int i = 0; i < n; ++i) p[i * C + c] = x[c][i];
  multiply<C>(A, p, q);
  bool any = false;
  for (int c = 0; c < C; ++c) {
    iterations[c] = 0;
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += b[c][i] * b[c][i];
    bb[c] = s;
    active[c] = false;
    rr[c] = 0.0;
    if (bb[c] == 0.0) {
      std::fill(x[c], x[c] + n, 0.0);
      continue;
    }
    for (int i = 0; i < n; ++i) r[i * C + c] = b[c][i] - q[i * C + c];
    threshold[c] = std::max(tolerance * tolerance * bb[c], std::numeric_limits<double>::min());
    rr[c] = dot<C>(r, r, n, c);
    active[c] = !(rr[c] < threshold[c]);
    any = any || active[c];
  }
  if (any) {
    precondition<C>(r, z);
    for (std::size_t k = 0; k < size; ++k) p[k] = z[k];
    for (int c = 0; c < C; ++c) rz[c] = dot<C>(r, z, n, c);
  }
  while (any) {
    multiply<C>(A, p, q);
    any = false;
    for (int c = 0; c < C; ++c) {
      if (!active[c]) continue;
      if (iterations[c] >= max_iterations) {
        active[c] = false;
        st.converged = false;
        continue;
      }
      ++iterations[c];
      const double pq = dot<C>(p, q, n, c);
      if (!(pq > 0.0)) {  // A not positive definite along p: stop where we are
        active[c] = false;
        st.converged = false;
        continue;
      }
      const double alpha = rz[c] / pq;
      double* xx = x[c];
      double s = 0.0;
      for (int i = 0; i < n; ++i) {
        xx[i] += alpha * p[i * C + c];
        r[i * C + c] -= alpha * q[i * C + c];
        s += r[i * C + c] * r[i * C + c];
      }
      rr[c] = s;
      if (rr[c] < threshold[c]) active[c] = false;
      any = any || active[c];
    }
    if (!any) break;
    precondition<C>(r, z);
    for (int c = 0; c < C; ++c) {
      if (!active[c]) continue;
      const double rz_old = rz[c];
      rz[c] = dot<C>(r, z, n, c);
      const double beta = rz[c] / rz_old;
      for (int i = 0; i < n; ++i) p[i * C + c] = z[i * C + c] + beta * p[i * C + c];
    }
  }
  for (int c = 0; c < C; ++c) {
    st.iterations = std::max(st.iterations, iterations[c]);
    if (bb[c] > 0.0) st.residual = std::max(st.residual, std::sqrt(rr[c] / bb[c]));
  }
  return st;
}

CgStats ConjugateGradientIC0::solve(const SymmetricRows& A, const double* b, double* x,
                                    double tolerance, int max_iterations) {
  return run<1>(A, &b, &x, tolerance, max_iterations);
}

CgStats ConjugateGradientIC0::solve(const SymmetricRows& A, const double* const* b,
                                    double* const* x, int count, double tolerance,
                                    int max_iterations) {
  switch (count) {
    case 1: return run<1>(A, b, x, tolerance, max_iterations);
    case 2: return run<2>(A, b, x, tolerance, max_iterations);
    case 3: return run<3>(A, b, x, tolerance, max_iterations);
    default: throw std::invalid_argument("ConjugateGradientIC0: 1 to 3 right-hand sides");
  }
}

}  // namespace sph::physics
