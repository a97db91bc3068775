#include "sph/physics/modified_cam_clay.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sph/physics/linear_elastic.h"

namespace sph::physics {

namespace {

// Largest |exponent| of one sub-increment's exp(); beyond it a single sub-increment would
// change p by more than e^20 (only reached by absurd strain increments, which are capped).
constexpr double kMaxExponent = 20.0;

double clamp(double v, double lo, double hi) {
  if (!(v == v)) return lo;
  return std::min(hi, std::max(lo, v));
}

// Illinois (modified regula falsi) root of f on the bracket [a, b], f(a) f(b) <= 0. Keeps the
// bracket, so it cannot diverge, and converges superlinearly; stops on |b - a| <= xtol,
// |f| <= ftol, f = 0 or after 200 steps.
template <class F>
double bracketed_root(F&& f, double a, double b, double fa, double fb, double xtol,
                      double ftol) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  int side = 0;
  double c = 0.5 * (a + b);
  for (int it = 0; it < 200; ++it) {
    c = (fa * b - fb * a) / (fa - fb);
    const double lo = std::min(a, b), hi = std::max(a, b);
    if (!(c > lo && c < hi)) c = 0.5 * (a + b);
    const double fc = f(c);
    if (fc == 0.0 || std::fabs(fc) <= ftol) return c;
    if ((fc > 0.0) == (fb > 0.0)) {
      b = c;
      fb = fc;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = c;
      fa = fc;
      if (side == 1) fb *= 0.5;
      side = 1;
    }
    if (std::fabs(b - a) <= xtol) return (fa * b - fb * a) / (fa - fb);
  }
  return c;
}

template <class S>
struct PointState {
  double p;        // compression positive
  S dev;           // deviator
  double pc;
  double v;        // specific volume 1 + e
};

// One backward-Euler sub-increment; returns true if plastic.
template <class S>
bool sub_increment(const CamClay& m, PointState<S>& st, const StrainOfStress<S>& de,
                   double& eq_plastic, double& vol_plastic) {
  const double v = st.v;
  const double a = v / m.kappa;
  const double b = v / (m.lambda - m.kappa);
  const double deps_v = -trace(de);   // compaction positive
  const S dd = strain_deviator(de);
  const ElasticModuli el = elastic_moduli_from_bulk(a * st.p, m.poisson);
  const double G = el.G;

  const double p_tr = clamp(st.p * std::exp(clamp(a * deps_v, -kMaxExponent, kMaxExponent)),
                            m.p_min, m.p_max);
  const S s_tr = st.dev + dd * (2.0 * G);
  const double q_tr = std::sqrt(1.5 * contract(s_tr));
  const double pc_n = st.pc;
  const double M2 = m.M * m.M;
  st.v = clamp(v * std::exp(clamp(-deps_v, -kMaxExponent, kMaxExponent)), 1e-3, 1e3);

  const double f_tr = q_tr * q_tr + M2 * p_tr * (p_tr - pc_n);
  if (f_tr <= 0.0 || !(G > 0.0)) {
    st.p = p_tr;
    st.dev = s_tr;
    return false;
  }

  // Inner problem: x = dgamma M^2 (2 p(x) - p_c(x)) for a given dgamma; h(x) increases in x
  // and the root lies between 0 and x_star, where 2 p(x_star) = p_c(x_star).
  const double x_star = std::log(2.0 * p_tr / pc_n) / (a + b);
  auto solve_x = [&](double dgM2) {
    if (x_star == 0.0 || dgM2 <= 0.0) return 0.0;
    auto h = [&](double x) {
      return x - dgM2 * (2.0 * p_tr * std::exp(-a * x) - pc_n * std::exp(b * x));
    };
    const double h0 = -dgM2 * (2.0 * p_tr - pc_n);
    const double lo = std::min(0.0, x_star), hi = std::max(0.0, x_star);
    const double hlo = lo == 0.0 ? h0 : x_star, hhi = hi == 0.0 ? h0 : x_star;
    return bracketed_root(h, lo, hi, hlo, hhi, 1e-15 * std::fabs(x_star), 0.0);
  };
  double x = 0.0, p = p_tr, pc = pc_n;
  auto state_at = [&](double t) {
    x = t >= 1.0 ? x_star : solve_x(t / ((1.0 - t) * 6.0 * G) * M2);
    p = p_tr * std::exp(-a * x);
    pc = pc_n * std::exp(b * x);
  };
  const double scale = q_tr * q_tr + M2 * (p_tr * p_tr + pc_n * pc_n);
  auto F = [&](double t) {
    state_at(t);
    const double q = q_tr * (1.0 - t);
    return (q * q + M2 * p * (p - pc)) / scale;
  };
  const double F0 = f_tr / scale;
  const double F1 = F(1.0);   // = -M^2 p^2 / scale < 0
  const double t = bracketed_root(F, 0.0, 1.0, F0, F1, 1e-15, 1e-15);
  state_at(t);   // the state of the accepted root

  // Close the root's residual exactly: with p and p_c of the root (kept within the floor and
  // ceiling) q is set on the ellipse, q = sqrt(M^2 p (p_c - p)); it differs from
  // q_tr (1 - t) only by the root tolerance, and leaves f = 0 to rounding.
  p = clamp(p, m.p_min, m.p_max);
  pc = clamp(pc, m.p_min, m.p_max);
  const double q = std::sqrt(std::max(0.0, M2 * p * (pc - p)));
  const S dev = q_tr > 0.0 ? s_tr * std::min(1.0, q / q_tr) : S{};
  eq_plastic += std::sqrt(2.0 / 3.0 * contract((s_tr - dev) * (1.0 / (2.0 * G))));
  vol_plastic += x;
  st.dev = dev;
  st.p = p;
  st.pc = pc;
  return true;
}

}  // namespace

CamClay make_cam_clay(double lambda, double kappa, double M, double poisson) {
  if (!(kappa > 0.0 && lambda > kappa) || !std::isfinite(lambda))
    throw std::invalid_argument("Cam-Clay needs 0 < kappa < lambda, got lambda = " +
                                std::to_string(lambda) + ", kappa = " + std::to_string(kappa));
  if (!(M > 0.0) || !std::isfinite(M))
    throw std::invalid_argument("Cam-Clay M must be positive, got " + std::to_string(M));
  if (!(poisson > -1.0 && poisson < 0.5))
    throw std::invalid_argument("Poisson's ratio must lie in (-1, 0.5), got " +
                                std::to_string(poisson));
  CamClay m;
  m.lambda = lambda;
  m.kappa = kappa;
  m.M = M;
  m.poisson = poisson;
  return m;
}

CamClayState cam_clay_initial_state(double p0, double ocr, double e0) {
  CamClayState s;
  s.stress = {-p0, -p0, -p0, 0.0};
  s.pc = ocr * p0;
  s.e = e0;
  return s;
}

namespace {
template <class S>
double yield_of(const CamClay& m, const S& s, double pc) {
  const double q = von_mises_q(s), p = pressure(s);
  return q * q + m.M * m.M * p * (p - pc);
}
}  // namespace

double cam_clay_yield(const CamClay& m, const Stress2& s, double pc) { return yield_of(m, s, pc); }
double cam_clay_yield(const CamClay& m, const Stress3& s, double pc) { return yield_of(m, s, pc); }

double cam_clay_bulk_modulus(const CamClay& m, double p, double e) {
  return (1.0 + e) * std::max(p, m.p_min) / m.kappa;
}

double cam_clay_undrained_critical_p(const CamClay& m, double p0, double pc0) {
  return p0 * std::pow(pc0 / (2.0 * p0), (m.lambda - m.kappa) / m.lambda);
}

namespace {

template <class S>
CamClayResultOf<S> update(const CamClay& m, const CamClayStateOf<S>& in,
                          const StrainOfStress<S>& de_in) {
  using E = StrainOfStress<S>;
  const E de = clamp_increment(de_in);
  PointState<S> st;
  st.p = clamp(pressure(in.stress), m.p_min, m.p_max);
  st.dev = deviator(in.stress);
  if (!finite(st.dev)) st.dev = S{};
  st.pc = clamp(in.pc, m.p_min, m.p_max);
  st.v = clamp(1.0 + in.e, 1e-3, 1e3);

  // Sub-increments: each changes ln p elastically, and q/p, by about substep_size at most.
  const double a = st.v / m.kappa;
  const S dd = strain_deviator(de);
  const double G_over_p =
      elastic_moduli_from_bulk(a, m.poisson).G;   // G / p for K = v p / kappa
  const double size = std::max(a * std::fabs(trace(de)),
                               3.0 * G_over_p * std::sqrt(2.0 / 3.0 * contract(dd)));
  const double nreal = std::ceil(size / m.substep_size);
  const int n = static_cast<int>(clamp(nreal, 1.0, static_cast<double>(m.max_substeps)));
  const E sub = de * (1.0 / n);

  CamClayResultOf<S> r;
  for (int k = 0; k < n; ++k)
    r.plastic |= sub_increment(m, st, sub, r.plastic_shear, r.plastic_volumetric);
  r.substeps = n;
  r.state.stress = isotropic_plus(-st.p, st.dev);
  r.state.pc = st.pc;
  r.state.e = st.v - 1.0;
  return r;
}

}  // namespace

CamClayResult modified_cam_clay_update(const CamClay& m, const CamClayState& in,
                                       const Strain2& de) {
  return update(m, in, de);
}
CamClayResultOf<Stress3> modified_cam_clay_update(const CamClay& m,
                                                  const CamClayStateOf<Stress3>& in,
                                                  const Strain3& de) {
  return update(m, in, de);
}

}  // namespace sph::physics
