#include "sph/physics/artificial_stress_monaghan2000.h"

#include "sph/neighbors/parallel_threshold.h"
#include "sph/physics/stress_fields.h"

#include <cmath>

#include <Eigen/Dense>

namespace sph::physics {

namespace {
// f_ij^n: the exponent is 4 (Gray et al. 2001) in every scene; two multiplications instead of
// std::pow, which was half the cost of a 3D solid step.
inline double power(double x, double n) {
  if (n == 4.0) {
    const double x2 = x * x;
    return x2 * x2;
  }
  return std::pow(x, n);
}
}  // namespace

StressTerm2 artificial_stress_tensor(double epsilon, double sxx, double syy, double sxy,
                                     double rho) {
  // Principal angle: tan 2 theta = 2 sxy / (sxx - syy).
  const double theta = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  const double c = std::cos(theta), s = std::sin(theta);
  const double c2 = c * c, s2 = s * s, cs = c * s;
  const double p1 = c2 * sxx + 2.0 * cs * sxy + s2 * syy;
  const double p2 = s2 * sxx - 2.0 * cs * sxy + c2 * syy;
  const double f = -epsilon / (rho * rho);
  const double r1 = p1 > 0.0 ? f * p1 : 0.0;
  const double r2 = p2 > 0.0 ? f * p2 : 0.0;
  return {c2 * r1 + s2 * r2, s2 * r1 + c2 * r2, cs * (r1 - r2)};
}

void add_artificial_stress(const ArtificialStress& as, const neighbors::PairList& pairs,
                           const std::vector<double>& m, const std::vector<double>& rho,
                           const StressFields& st, const std::vector<char>& active,
                           std::vector<StressTerm2>& R, std::vector<Vec2>& acc) {
  const int n = pairs.size();
  R.resize(n);
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i)
    R[i] = artificial_stress_tensor(as.epsilon, st.sxx[i], st.syy[i], st.sxy[i], rho[i]);
  const double inv = as.W_dp > 0.0 ? 1.0 / as.W_dp : 0.0;
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    if (!active[i]) continue;
    Vec2 a;
    for (int k = pairs.offset[i]; k < pairs.offset[i + 1]; ++k) {
      const int j = pairs.j[k];
      const double txx = R[i].xx + R[j].xx, tyy = R[i].yy + R[j].yy, txy = R[i].xy + R[j].xy;
      if (txx == 0.0 && tyy == 0.0 && txy == 0.0) continue;
      const double fn = power(pairs.W[k] * inv, as.exponent);
      const Vec2 g = pairs.gradW[k];
      a.x += m[j] * fn * (txx * g.x + txy * g.y);
      a.y += m[j] * fn * (txy * g.x + tyy * g.y);
    }
    acc[i] = acc[i] + a;
  }
}

Stress3 artificial_stress_tensor(double epsilon, const Stress3& s, double rho) {
  Eigen::Matrix3d m;
  m << s.xx, s.xy, s.xz, s.xy, s.yy, s.yz, s.xz, s.yz, s.zz;
  if (!m.allFinite()) return {};
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(m);
  const Eigen::Vector3d lam = eig.eigenvalues();
  if (!(lam.maxCoeff() > 0.0)) return {};   // no tension: no term
  const double f = -epsilon / (rho * rho);
  Eigen::Vector3d r;
  for (int a = 0; a < 3; ++a) r[a] = lam[a] > 0.0 ? f * lam[a] : 0.0;
  const Eigen::Matrix3d& Q = eig.eigenvectors();
  const Eigen::Matrix3d R = Q * r.asDiagonal() * Q.transpose();
  return {R(0, 0), R(1, 1), R(2, 2), R(0, 1), R(0, 2), R(1, 2)};
}

void add_artificial_stress(const ArtificialStress& as, const neighbors::PairList3& pairs,
                           const std::vector<double>& m, const std::vector<double>& rho,
                           const StressFields& st, const std::vector<char>& active,
                           std::vector<Stress3>& R, std::vector<Vec3>& acc) {
  const int n = pairs.size();
  R.resize(n);
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i)
    R[i] = artificial_stress_tensor(as.epsilon, stress_at<3>(st, i), rho[i]);
  const double inv = as.W_dp > 0.0 ? 1.0 / as.W_dp : 0.0;
#pragma omp parallel for schedule(static) if (run_parallel(n))
  for (int i = 0; i < n; ++i) {
    if (!active[i]) continue;
    Vec3 a;
    for (int k = pairs.offset[i]; k < pairs.offset[i + 1]; ++k) {
      const int j = pairs.j[k];
      const Stress3 t = R[i] + R[j];
      if (t.xx == 0.0 && t.yy == 0.0 && t.zz == 0.0 && t.xy == 0.0 && t.xz == 0.0 &&
          t.yz == 0.0)
        continue;
      const double fn = power(pairs.W[k] * inv, as.exponent);
      const Vec3 g = pairs.gradW[k];
      a.x += m[j] * fn * (t.xx * g.x + t.xy * g.y + t.xz * g.z);
      a.y += m[j] * fn * (t.xy * g.x + t.yy * g.y + t.yz * g.z);
      a.z += m[j] * fn * (t.xz * g.x + t.yz * g.y + t.zz * g.z);
    }
    acc[i] = acc[i] + a;
  }
}

}  // namespace sph::physics
