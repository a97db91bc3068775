#include "sph/physics/excess_pore_pressure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "sph/geometry/gravity_columns.h"

namespace sph::physics {

template <int D>
void excess_pore_pressure(const std::vector<Vec<D>>& x, const std::vector<double>& p,
                          const std::vector<char>& water, const std::vector<char>& wall,
                          const Vec<D>& g, double rho_w, double dx, std::vector<double>& out) {
  const int n = static_cast<int>(x.size());
  out.assign(n, 0.0);
  const double gn = norm(g);
  if (n == 0 || !(gn > 0)) {
    for (int i = 0; i < n; ++i)
      if (!wall[i]) out[i] = p[i];
    return;
  }
  const Vec<D> down = g / gn;
  const geometry::GravityColumns cols = geometry::columns_across(down, dx);
  // The water's surface in each column: its top particle's elevation plus half a spacing.
  std::map<geometry::Column, double> top;
  for (int i = 0; i < n; ++i) {
    if (!water[i]) continue;
    const double z = -dot(x[i], down) + 0.5 * dx;
    auto it = top.try_emplace(cols.of(x[i]), z).first;
    it->second = std::max(it->second, z);
  }
  const long reach2 = D == 3 ? 1 : 0;
  for (int i = 0; i < n; ++i) {
    if (wall[i]) continue;
    const geometry::Column c = cols.of(x[i]);
    double eta = -std::numeric_limits<double>::infinity();
    for (long a = -1; a <= 1; ++a)
      for (long b = -reach2; b <= reach2; ++b) {
        const auto it = top.find({c.first + a, c.second + b});
        if (it != top.end()) eta = std::max(eta, it->second);
      }
    const double depth = std::isfinite(eta) ? std::max(0.0, eta + dot(x[i], down)) : 0.0;
    out[i] = p[i] - rho_w * gn * depth;
  }
}

template void excess_pore_pressure<2>(const std::vector<Vec2>&, const std::vector<double>&,
                                      const std::vector<char>&, const std::vector<char>&,
                                      const Vec2&, double, double, std::vector<double>&);
template void excess_pore_pressure<3>(const std::vector<Vec3>&, const std::vector<double>&,
                                      const std::vector<char>&, const std::vector<char>&,
                                      const Vec3&, double, double, std::vector<double>&);

}  // namespace sph::physics
