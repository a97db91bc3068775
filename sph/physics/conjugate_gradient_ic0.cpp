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

// f(b) for each block b of `blocks`, the blocks on the team's threads; one block runs
// inline, outside any OpenMP construct.
template <class F>
void each_block(int blocks, F&& f) {
  if (blocks == 1) {
    f(0);
    return;
  }
#pragma omp parallel for schedule(static)
  for (int b = 0; b < blocks; ++b) f(b);
}

}  // namespace

// The ordering of the unknowns for the factor. One block: as given. Several: the rows of
// each block that couple to no row of a lower block first, block after block (in their
// order), then the separator: the rows that do couple to a lower block, in their order. A row
// of block b outside the separator then couples only to its own block and to the separator
// (a row of a higher block coupled to it has a neighbour in a lower block), so that the
// blocks' parts of L are independent and the separator's rows come last.
void ConjugateGradientIC0::order_rows(const SymmetricRows& A) {
  const int n = A.n;
  const int blocks = static_cast<int>(block_.size()) - 1;
  segment_.assign(blocks + 2, 0);
  perm_.clear();
  if (blocks == 1) {
    segment_[1] = segment_[2] = n;
    return;
  }
  perm_.resize(n);
  iperm_.resize(n);
  std::vector<char>& in_separator = separator_;
  in_separator.assign(n, 0);
  int next = 0;
  for (int b = 0; b < blocks; ++b) {
    segment_[b] = next;
    for (int i = block_[b]; i < block_[b + 1]; ++i) {
      // Rows are sorted: the first column is the lowest.
      in_separator[i] = A.outer[i] < A.outer[i + 1] && A.inner[A.outer[i]] < block_[b];
      if (!in_separator[i]) perm_[next++] = i;
    }
  }
  segment_[blocks] = next;
  for (int i = 0; i < n; ++i)
    if (in_separator[i]) perm_[next++] = i;
  segment_[blocks + 1] = next;
  for (int k = 0; k < n; ++k) iperm_[perm_[k]] = k;
}

// Rows [lo, hi) of L (in the factor's order), their pattern and A's values in place (or, in
// the given order, read from A):
// L_ik = (A_ik - sum_{m < k} L_im L_km) / L_kk over the pattern of A, k ascending (so that
// every L_im it reads is done), then L_ii from the row's squares. ok turns false at a pivot
// that is not positive.
void ConjugateGradientIC0::factorize_rows(const SymmetricRows* A, int lo, int hi, bool& ok) {
  for (int i = lo; i < hi && ok; ++i) {
    if (A) {
      // The given order: row i's lower pattern is the start of its sorted row of A, read
      // here, in the pass that factorises it.
      int t = lstart_[i];
      int k = A->outer[i];
      for (; k < A->outer[i + 1] && A->inner[k] < i; ++k, ++t) {
        lcol_[t] = A->inner[k];
        lval_[t] = A->value[k];
      }
      inv_diag_[i] = k < A->outer[i + 1] && A->inner[k] == i ? A->value[k] : 0.0;
    }
    // Row i is scattered into a dense work row: its entries off the pattern stay zero, so
    // the sum over row k's columns needs no test of which ones row i shares (row k's
    // columns are all below k, whose values in the work row are final by then). Blocks
    // factorised at once use disjoint parts of it.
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
    const double pivot = inv_diag_[i] - sq;   // A_ii, put there by factorize
    if (!(pivot > 0.0) || !std::isfinite(pivot)) ok = false;
    else inv_diag_[i] = 1.0 / std::sqrt(pivot);
  }
}

bool ConjugateGradientIC0::factorize(const SymmetricRows& A) {
  const int n = A.n;
  const int* outer = A.outer;
  const int* inner = A.inner;
  const double* value = A.value;
  const int blocks = std::max(1, std::min(kMaxBlocks, n / rows_per_block_));
  block_.resize(blocks + 1);
  for (int b = 0; b <= blocks; ++b)
    block_[b] = static_cast<int>(static_cast<long>(n) * b / blocks);
  partial_.resize(blocks);
  order_rows(A);
  const bool permuted = !perm_.empty();
  lstart_.resize(n + 1);
  inv_diag_.resize(n);
  lstart_[0] = 0;
  if (!permuted) {
    // Row i's lower pattern is the start of its sorted row of A (copied by factorize_rows).
    for (int i = 0; i < n; ++i) {
      int c = 0;
      for (int e = outer[i]; e < outer[i + 1] && inner[e] < i; ++e) ++c;
      lstart_[i + 1] = lstart_[i] + c;
    }
    lcol_.resize(lstart_[n]);
    lval_.resize(lstart_[n]);
  } else {
    // The lower pattern in the factor's order, sorted (the separator's rows mix blocks), with
    // A's values; A_ii waits in inv_diag_.
    const int* perm = perm_.data();
    const int* iperm = iperm_.data();
    for (int k = 0; k < n; ++k) {
      const int i = perm[k];
      int c = 0;
      for (int e = outer[i]; e < outer[i + 1]; ++e) c += iperm[inner[e]] < k;
      lstart_[k + 1] = lstart_[k] + c;
    }
    lcol_.resize(lstart_[n]);
    lval_.resize(lstart_[n]);
#pragma omp parallel for schedule(static) if (run_parallel(n))
    for (int k = 0; k < n; ++k) {
      const int i = perm[k];
      int t = lstart_[k];
      double aii = 0.0;
      for (int e = outer[i]; e < outer[i + 1]; ++e) {
        const int c = iperm[inner[e]];
        if (c < k) {
          int u = t++;
          for (; u > lstart_[k] && lcol_[u - 1] > c; --u) {
            lcol_[u] = lcol_[u - 1];
            lval_[u] = lval_[u - 1];
          }
          lcol_[u] = c;
          lval_[u] = value[e];
        } else if (c == k) {
          aii = value[e];
        }
      }
      inv_diag_[k] = aii;
    }
  }
  // Zero between rows and calls; grown, never shrunk (assign would reallocate whenever the
  // number of unknowns creeps up).
  if (work_.size() < static_cast<std::size_t>(n)) work_.resize(n, 0.0);
  bool ok = true;
  if (!permuted) {
    factorize_rows(&A, 0, n, ok);
  } else {
#pragma omp parallel for schedule(static) reduction(&& : ok)
    for (int b = 0; b < blocks; ++b) factorize_rows(nullptr, segment_[b], segment_[b + 1], ok);
    if (ok) factorize_rows(nullptr, segment_[blocks], segment_[blocks + 1], ok);
  }
  factorised_ = ok;
  if (!factorised_) {
    // Diagonal preconditioner: z = r / diag(A), in the unknowns' own order.
    perm_.clear();
    for (int i = 0; i < n; ++i) {
      double d = 0.0;
      for (int k = outer[i]; k < outer[i + 1]; ++k)
        if (inner[k] == i) d = value[k];
      inv_diag_[i] = d > 0.0 ? 1.0 / d : 1.0;
    }
  }
  return factorised_;
}

// Component c of the dot product of two interleaved vectors, summed block by block.
template <int C>
double ConjugateGradientIC0::dot(const double* a, const double* b, int c) {
  const int blocks = static_cast<int>(partial_.size());
  double* part = partial_.data();
  each_block(blocks, [&](int k) {
    double s = 0.0;
    for (int i = block_[k]; i < block_[k + 1]; ++i)
      s += a[static_cast<std::size_t>(i) * C + c] * b[static_cast<std::size_t>(i) * C + c];
    part[k] = s;
  });
  double s = 0.0;
  for (int k = 0; k < blocks; ++k) s += part[k];
  return s;
}

// L y = r over rows [lo, hi) of the factor's order, then (backward) L^T z = y over them by
// the columns of L^T (the rows of L), in place in z. A block's rows reach no column outside
// it; the separator's reach every block, so its forward part runs after the blocks' and its
// backward part before them.
template <int C>
void ConjugateGradientIC0::forward(int lo, int hi, const double* r, double* z) const {
  const double* d = inv_diag_.data();
  const int* ls = lstart_.data();
  const int* lc = lcol_.data();
  const double* lv = lval_.data();
  for (int i = lo; i < hi; ++i) {
    double s[C];
    for (int c = 0; c < C; ++c) s[c] = r[static_cast<std::size_t>(i) * C + c];
    for (int a = ls[i]; a < ls[i + 1]; ++a) {
      const double l = lv[a];
      const double* zk = z + static_cast<std::size_t>(lc[a]) * C;
      for (int c = 0; c < C; ++c) s[c] -= l * zk[c];
    }
    for (int c = 0; c < C; ++c) z[static_cast<std::size_t>(i) * C + c] = s[c] * d[i];
  }
}

template <int C>
void ConjugateGradientIC0::backward(int lo, int hi, double* z) const {
  const double* d = inv_diag_.data();
  const int* ls = lstart_.data();
  const int* lc = lcol_.data();
  const double* lv = lval_.data();
  for (int i = hi - 1; i >= lo; --i) {
    double zi[C];
    for (int c = 0; c < C; ++c) {
      zi[c] = z[static_cast<std::size_t>(i) * C + c] * d[i];
      z[static_cast<std::size_t>(i) * C + c] = zi[c];
    }
    for (int a = ls[i]; a < ls[i + 1]; ++a) {
      const double l = lv[a];
      double* zk = z + static_cast<std::size_t>(lc[a]) * C;
      for (int c = 0; c < C; ++c) zk[c] -= l * zi[c];
    }
  }
}

template <int C>
void ConjugateGradientIC0::precondition(const double* r, double* z) {
  const int n = static_cast<int>(inv_diag_.size());
  const double* d = inv_diag_.data();
  if (!factorised_) {
#pragma omp parallel for schedule(static) if (run_parallel(n))
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < C; ++c) z[i * C + c] = r[i * C + c] * d[i];
    return;
  }
  const int blocks = static_cast<int>(block_.size()) - 1;
  if (perm_.empty()) {
    forward<C>(0, n, r, z);
    backward<C>(0, n, z);
    return;
  }
  // In the factor's order: r gathered, z swept there and scattered back.
  const std::size_t size = static_cast<std::size_t>(n) * C;
  rp_.resize(size);
  zp_.resize(size);
  double* rp = rp_.data();
  double* zp = zp_.data();
  const int* perm = perm_.data();
  const int sep = segment_[blocks], end = segment_[blocks + 1];
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (int k = 0; k < n; ++k)
      for (int c = 0; c < C; ++c) rp[static_cast<std::size_t>(k) * C + c] = r[static_cast<std::size_t>(perm[k]) * C + c];
#pragma omp for schedule(static)
    for (int b = 0; b < blocks; ++b) forward<C>(segment_[b], segment_[b + 1], rp, zp);
#pragma omp single
    {
      forward<C>(sep, end, rp, zp);
      backward<C>(sep, end, zp);
    }
#pragma omp for schedule(static)
    for (int b = 0; b < blocks; ++b) backward<C>(segment_[b], segment_[b + 1], zp);
#pragma omp for schedule(static)
    for (int k = 0; k < n; ++k)
      for (int c = 0; c < C; ++c) z[static_cast<std::size_t>(perm[k]) * C + c] = zp[static_cast<std::size_t>(k) * C + c];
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
  if (block_.empty() || block_.back() != n) {   // not factorised for this size: one block
    block_.assign({0, n});
    partial_.resize(1);
  }
  const int blocks = static_cast<int>(block_.size()) - 1;
  double* part = partial_.data();
  auto total = [&] {
    double t = 0.0;
    for (int k = 0; k < blocks; ++k) t += part[k];
    return t;
  };
  each_block(blocks, [&](int k) {
    for (int i = block_[k]; i < block_[k + 1]; ++i)
      for (int c = 0; c < C; ++c) p[i * C + c] = x[c][i];
  });
  multiply<C>(A, p, q);
  bool any = false;
  for (int c = 0; c < C; ++c) {
    iterations[c] = 0;
    const double* bc = b[c];
    each_block(blocks, [&](int k) {
      double s = 0.0;
      for (int i = block_[k]; i < block_[k + 1]; ++i) s += bc[i] * bc[i];
      part[k] = s;
    });
    bb[c] = total();
    active[c] = false;
    rr[c] = 0.0;
    if (bb[c] == 0.0) {
      std::fill(x[c], x[c] + n, 0.0);
      continue;
    }
    each_block(blocks, [&](int k) {
      for (int i = block_[k]; i < block_[k + 1]; ++i) r[i * C + c] = bc[i] - q[i * C + c];
    });
    threshold[c] = std::max(tolerance * tolerance * bb[c], std::numeric_limits<double>::min());
    rr[c] = dot<C>(r, r, c);
    active[c] = !(rr[c] < threshold[c]);
    any = any || active[c];
  }
  if (any) {
    precondition<C>(r, z);
    each_block(blocks, [&](int k) {
      for (std::size_t e = static_cast<std::size_t>(block_[k]) * C; e < static_cast<std::size_t>(block_[k + 1]) * C; ++e) p[e] = z[e];
    });
    for (int c = 0; c < C; ++c) rz[c] = dot<C>(r, z, c);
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
      const double pq = dot<C>(p, q, c);
      if (!(pq > 0.0)) {  // A not positive definite along p: stop where we are
        active[c] = false;
        st.converged = false;
        continue;
      }
      const double alpha = rz[c] / pq;
      double* xx = x[c];
      each_block(blocks, [&](int k) {
        double s = 0.0;
        for (int i = block_[k]; i < block_[k + 1]; ++i) {
          xx[i] += alpha * p[i * C + c];
          r[i * C + c] -= alpha * q[i * C + c];
          s += r[i * C + c] * r[i * C + c];
        }
        part[k] = s;
      });
      rr[c] = total();
      if (rr[c] < threshold[c]) active[c] = false;
      any = any || active[c];
    }
    if (!any) break;
    precondition<C>(r, z);
    for (int c = 0; c < C; ++c) {
      if (!active[c]) continue;
      const double rz_old = rz[c];
      rz[c] = dot<C>(r, z, c);
      const double beta = rz[c] / rz_old;
      each_block(blocks, [&](int k) {
        for (int i = block_[k]; i < block_[k + 1]; ++i) p[i * C + c] = z[i * C + c] + beta * p[i * C + c];
      });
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
