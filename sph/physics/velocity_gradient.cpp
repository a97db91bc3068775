#include "sph/physics/velocity_gradient.h"

#include "sph/neighbors/parallel_threshold.h"

namespace sph::physics {

void velocity_gradient(const neighbors::PairList& pairs, const std::vector<double>& m,
                       const std::vector<double>& rho, const std::vector<Vec2>& v,
                       const std::vector<char>& corrected, std::vector<VelocityGradient>& L) {
  const int n = pairs.size();
  L.assign(n, VelocityGradient{});
#pragma omp parallel for schedule(static) if (n >= kParallelMinParticles)
  for (int i = 0; i < n; ++i) {
    VelocityGradient g, B;   // B stored as a gradient: B.ab = sum V (x_j - x_i)_a dW/dx_b
    for (int k = pairs.offset[i]; k < pairs.offset[i + 1]; ++k) {
      const int j = pairs.j[k];
      const Vec2 dv = v[j] - v[i];
      const double V = m[j] / rho[j];
      const Vec2 gw = pairs.gradW[k];
      add_pair_to_velocity_gradient(g, V, dv.x, dv.y, gw.x, gw.y);
      if (corrected[i]) add_pair_to_velocity_gradient(B, V, -pairs.rij[k].x, -pairs.rij[k].y, gw.x, gw.y);
    }
    if (corrected[i]) {
      const double det = B.xx * B.yy - B.xy * B.yx;
      if (det > 0.1) {
        // L = G B^-1 with B^-1 = [[yy, -xy], [-yx, xx]] / det.
        const double ixx = B.yy / det, ixy = -B.xy / det, iyx = -B.yx / det, iyy = B.xx / det;
        VelocityGradient c;
        c.xx = g.xx * ixx + g.xy * iyx;
        c.xy = g.xx * ixy + g.xy * iyy;
        c.yx = g.yx * ixx + g.yy * iyx;
        c.yy = g.yx * ixy + g.yy * iyy;
        g = c;
      }
    }
    L[i] = g;
  }
}

void velocity_gradient(const neighbors::PairList3& pairs, const std::vector<double>& m,
                       const std::vector<double>& rho, const std::vector<Vec3>& v,
                       const std::vector<char>& corrected, std::vector<VelocityGradient3>& L) {
  const int n = pairs.size();
  L.assign(n, VelocityGradient3{});
#pragma omp parallel for schedule(static) if (n >= kParallelMinParticles)
  for (int i = 0; i < n; ++i) {
    VelocityGradient3 g, B;
    for (int k = pairs.offset[i]; k < pairs.offset[i + 1]; ++k) {
      const int j = pairs.j[k];
      const double V = m[j] / rho[j];
      add_pair_to_velocity_gradient(g, V, v[j] - v[i], pairs.gradW[k]);
      if (corrected[i]) add_pair_to_velocity_gradient(B, V, pairs.rij[k] * -1.0, pairs.gradW[k]);
    }
    if (corrected[i]) {
      const auto& b = B.a;
      const double c00 = b[1][1] * b[2][2] - b[1][2] * b[2][1];
      const double c01 = b[1][2] * b[2][0] - b[1][0] * b[2][2];
      const double c02 = b[1][0] * b[2][1] - b[1][1] * b[2][0];
      const double det = b[0][0] * c00 + b[0][1] * c01 + b[0][2] * c02;
      if (det > 0.1) {
        // B^-1 = adj(B) / det.
        double inv[3][3];
        inv[0][0] = c00 / det;
        inv[1][0] = c01 / det;
        inv[2][0] = c02 / det;
        inv[0][1] = (b[0][2] * b[2][1] - b[0][1] * b[2][2]) / det;
        inv[1][1] = (b[0][0] * b[2][2] - b[0][2] * b[2][0]) / det;
        inv[2][1] = (b[0][1] * b[2][0] - b[0][0] * b[2][1]) / det;
        inv[0][2] = (b[0][1] * b[1][2] - b[0][2] * b[1][1]) / det;
        inv[1][2] = (b[0][2] * b[1][0] - b[0][0] * b[1][2]) / det;
        inv[2][2] = (b[0][0] * b[1][1] - b[0][1] * b[1][0]) / det;
        VelocityGradient3 c;
        for (int r = 0; r < 3; ++r)
          for (int q = 0; q < 3; ++q)
            for (int k = 0; k < 3; ++k) c.a[r][q] += g.a[r][k] * inv[k][q];
        g = c;
      }
    }
    L[i] = g;
  }
}

}  // namespace sph::physics
