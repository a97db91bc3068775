#include "sph/neighbors/pair_list.h"

#include <variant>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "sph/neighbors/parallel_threshold.h"

namespace sph::neighbors {

namespace {

// One pass over the candidates into arrays sized for all of them (their capacity survives
// from the previous build), then cut to the pairs found.
template <class V, class K>
void build_serial(const std::vector<V>& x, const NeighborRows& cand, const K& kernel,
                  double s2, const PeriodicX& per, PairListOf<V>& out) {
  const int n = static_cast<int>(x.size());
  const std::size_t cap = static_cast<std::size_t>(cand.offset[n]);
  out.j.resize(cap);
  out.rij.resize(cap);
  out.r.resize(cap);
  out.W.resize(cap);
  out.gradW.resize(cap);
  int* oj = out.j.data();
  V* orij = out.rij.data();
  double* orr = out.r.data();
  double* ow = out.W.data();
  V* og = out.gradW.data();
  int p = 0;
  out.offset[0] = 0;
  for (int i = 0; i < n; ++i) {
    const V xi = x[i];
    for (int k = cand.offset[i]; k < cand.offset[i + 1]; ++k) {
      const int j = cand.index[k];
      const V d = per.separation(xi, x[j]);
      const double d2 = norm2(d);
      if (d2 >= s2) continue;
      const double r = std::sqrt(d2);
      double w, g;
      kernel.W_gradient(r, w, g);
      oj[p] = j;
      orij[p] = d;
      orr[p] = r;
      ow[p] = w;
      og[p] = r > 0.0 ? d * g : V{};
      ++p;
    }
    out.offset[i + 1] = p;
  }
  out.j.resize(p);
  out.rij.resize(p);
  out.r.resize(p);
  out.W.resize(p);
  out.gradW.resize(p);
}

// Two parallel passes: count the pairs of each row, then fill the rows in place.
template <class V, class K>
void build_parallel(const std::vector<V>& x, const NeighborRows& cand, const K& kernel,
                    double s2, const PeriodicX& per, PairListOf<V>& out) {
  const int n = static_cast<int>(x.size());
  out.offset[0] = 0;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    int c = 0;
    for (int k = cand.offset[i]; k < cand.offset[i + 1]; ++k)
      if (norm2(per.separation(x[i], x[cand.index[k]])) < s2) ++c;
    out.offset[i + 1] = c;
  }
  for (int i = 0; i < n; ++i) out.offset[i + 1] += out.offset[i];
  const int total = out.offset[n];
  out.j.resize(total);
  out.rij.resize(total);
  out.r.resize(total);
  out.W.resize(total);
  out.gradW.resize(total);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    int p = out.offset[i];
    for (int k = cand.offset[i]; k < cand.offset[i + 1]; ++k) {
      const int j = cand.index[k];
      const V d = per.separation(x[i], x[j]);
      const double d2 = norm2(d);
      if (d2 >= s2) continue;
      const double r = std::sqrt(d2);
      double w, g;
      kernel.W_gradient(r, w, g);
      out.j[p] = j;
      out.rij[p] = d;
      out.r[p] = r;
      out.W[p] = w;
      out.gradW[p] = r > 0.0 ? d * g : V{};
      ++p;
    }
  }
}

template <class V, class K>
void build(const std::vector<V>& x, const NeighborRows& cand, const K& kernel, const PeriodicX& per,
           PairListOf<V>& out) {
  const int n = static_cast<int>(x.size());
  const double support = kernel.support();
  const double s2 = support * support;
  out.offset.resize(n + 1);
  if (run_serial(n)) build_serial(x, cand, kernel, s2, per, out);
  else build_parallel(x, cand, kernel, s2, per, out);
  out.W0 = kernel.W(0.0);
}
}  // namespace

void build_pairs(const std::vector<Vec2>& x, const NeighborRows& candidates,
                 const kernels::Kernel2& kernel, PairList& out, const PeriodicX& period) {
  std::visit([&](const auto& k) { build(x, candidates, k, period, out); }, kernel);
}

void build_pairs(const std::vector<Vec3>& x, const NeighborRows& candidates,
                 const kernels::Kernel3& kernel, PairList3& out, const PeriodicX& period) {
  std::visit([&](const auto& k) { build(x, candidates, k, period, out); }, kernel);
}

}  // namespace sph::neighbors
