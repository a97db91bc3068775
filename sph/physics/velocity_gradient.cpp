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

}  // namespace sph::physics
